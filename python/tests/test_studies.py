"""Sweeps and tuning: the CLI's rows and optimum, and the GIL released meanwhile."""

import csv
import json
import threading

import numpy as np
import pytest

import blocksim

CASCADE = "diagrams/closed_loop_cascade.xml"


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def assert_same_table(table, rows):
    assert len(table) == len(rows)
    assert list(table.keys()) == list(rows[0].keys())
    for i, row in enumerate(rows):
        for name, text in row.items():
            value = table[name][i]
            if isinstance(value, str):
                assert value == text, (i, name)
            elif text == "":
                assert np.isnan(value), (i, name)
            else:
                assert value == pytest.approx(float(text), rel=1e-9), (i, name)


def test_grid_sweep_has_the_cli_rows(cli, tmp_path):
    ran = cli("sweep", CASCADE, "--grid", "ML=2.5,5,8", "--metrics", "step", "--t-end", "3", "--jobs", "2",
              "--out", tmp_path / "cli.csv", "--quiet")
    assert ran.returncode == 0, ran.stderr
    table = blocksim.load(CASCADE).sweep(grid={"ML": [2.5, 5, 8]}, metrics="step", t_end=3, jobs=2)
    assert_same_table(table, read_rows(tmp_path / "cli.csv"))
    assert list(table["ML"]) == [2.5, 5, 8] and table["status"] == ["ok"] * 3


def test_monte_carlo_sweep_has_the_cli_rows(cli, tmp_path):
    cli("sweep", CASCADE, "--monte-carlo", "3", "--dist", "Kp=normal(126.82,10)", "--seed", "7", "--t-end", "1",
        "--metrics", "tracking", "--out", tmp_path / "cli.csv", "--quiet")
    table = blocksim.load(CASCADE).sweep(monte_carlo=3, distributions={"Kp": ("normal", 126.82, 10)}, seed=7,
                                         t_end=1, metrics="tracking")
    assert_same_table(table, read_rows(tmp_path / "cli.csv"))


def test_sweep_errors():
    d = blocksim.load(CASCADE)
    with pytest.raises(blocksim.InputError, match="sweep grid 'MLL'.*did you mean 'ML'"):
        d.sweep(grid={"MLL": [1]})
    with pytest.raises(blocksim.InputError, match="metrics step needs a logged column 'y'"):
        d.sweep(grid={"ML": [1]}, metrics="step", signal="y")
    with pytest.raises(blocksim.InputError, match="distributions to sample"):
        d.sweep(monte_carlo=2)


def test_sweep_as_pandas():
    pandas = pytest.importorskip("pandas")
    frame = blocksim.load(CASCADE).sweep(grid={"ML": [2.5, 5]}, t_end=0.5, as_pandas=True)
    assert isinstance(frame, pandas.DataFrame) and list(frame["ML"]) == [2.5, 5]


def test_sweep_releases_the_gil():
    """A Python thread keeps counting while the sweep runs: it could not if the sweep
    held the GIL (the counter would stay where it was when the sweep started)."""
    counter = {"n": 0, "stop": False}

    def count():
        while not counter["stop"]:
            counter["n"] += 1

    d = blocksim.load(CASCADE)
    worker = threading.Thread(target=count)
    worker.start()
    try:
        before = counter["n"]
        table = d.sweep(grid={"ML": [2.5, 5, 8, 2.5, 5, 8]}, t_end=5, jobs=2)
        during = counter["n"] - before
    finally:
        counter["stop"] = True
        worker.join()
    assert table["status"] == ["ok"] * 6
    # With the GIL held the count would advance only at Python's switch interval
    # boundaries of this thread, i.e. not at all during the C++ call.
    assert during > 10000, during


def test_tune_finds_the_cli_optimum(cli, tmp_path):
    args = ["--vary", "Kp=50:300", "--vary", "Kd=5:40", "--objective", "itae", "--experiment", "ML=5",
            "--experiment", "ML=8; weight:0.5", "--max-evals", "12", "--t-end", "2"]
    ran = cli("tune", CASCADE, *args, "--json", tmp_path / "t.json", "--quiet")
    assert ran.returncode == 0, ran.stderr
    expected = json.loads((tmp_path / "t.json").read_text())
    t = blocksim.load(CASCADE).tune(vary={"Kp": (50, 300), "Kd": (5, 40)}, objective="itae",
                                    experiments=[{"ML": 5}, {"ML": 8, "weight": 0.5}], max_evals=12, t_end=2)
    assert t.evaluations == expected["evaluations"]
    assert t.value == pytest.approx(expected["best_value"], rel=1e-12)
    for name, p in expected["parameters"].items():
        assert t.best[name] == pytest.approx(p["best"], rel=1e-12)
        assert t.start[name] == pytest.approx(p["start"], rel=1e-12)
    assert [x["label"] for x in t.experiments] == [x["label"] for x in expected["experiments"]]
    assert t.value <= t.start_value


def test_tune_errors():
    d = blocksim.load(CASCADE)
    with pytest.raises(blocksim.InputError, match="tune vary 'Kq'"):
        d.tune(vary={"Kq": (1, 2)})
    with pytest.raises(blocksim.InputError, match="objective rmse needs a logged column 'err'"):
        d.tune(vary={"Kp": (50, 300)}, objective="rmse", error="err")
    with pytest.raises(blocksim.InputError, match="low, high"):
        d.tune(vary={"Kp": (50,)})
