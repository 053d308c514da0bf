"""Running diagrams: the same rows as `blocksim run`, NumPy views, statistics, metrics."""

import csv
import glob
import math

import numpy as np
import pytest

import blocksim

# The shipped diagrams (tuned_gains_*.xml are parameter files for --params).
SHIPPED = sorted(p for p in glob.glob("diagrams/*.xml") if "<diagram" in open(p).read())


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in row] for row in rows[1:]])


@pytest.mark.parametrize("diagram", SHIPPED)
def test_to_csv_is_byte_identical_to_the_cli(diagram, cli, tmp_path):
    ran = cli("run", diagram, "--out", tmp_path / "cli.csv", "--quiet")
    assert ran.returncode in (0, 3), ran.stderr
    r = blocksim.load(diagram).run(check=False)
    r.to_csv(str(tmp_path / "py.csv"))
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()


@pytest.mark.parametrize("diagram", SHIPPED[:3])
def test_columns_are_the_csv_columns(diagram, cli, tmp_path):
    cli("run", diagram, "--out", tmp_path / "cli.csv", "--quiet")
    header, rows = read_csv(tmp_path / "cli.csv")
    r = blocksim.load(diagram).run(check=False)
    assert r.columns == header
    for c, name in enumerate(header):
        # The CSV has 10 significant digits.
        np.testing.assert_allclose(r[name], rows[:, c], rtol=6e-10, atol=1e-300)


def test_columns_are_read_only_views_of_one_buffer_that_outlive_the_result():
    r = blocksim.load("diagrams/closed_loop_cascade.xml").run(t_end=1)
    x = r["x"]
    assert np.shares_memory(x, r.values) and np.shares_memory(r.time, r.values)
    assert not x.flags.writeable
    with pytest.raises(ValueError):
        x[0] = 1.0
    expected = np.array(x)
    del r
    np.testing.assert_array_equal(x, expected)  # the view keeps the C++ result alive


def test_set_and_options_as_the_cli(cli, tmp_path):
    d = "diagrams/closed_loop_cascade.xml"
    cli("run", d, "--set", "ML=5", "--t-end", "3", "--rtol", "1e-8", "--out", tmp_path / "cli.csv", "--quiet")
    r = blocksim.load(d).run(set={"ML": 5}, t_end=3, rtol=1e-8)
    r.to_csv(str(tmp_path / "py.csv"))
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    assert r.time[-1] == 3.0 and r.parameters["ML"] == 5.0


def test_stats_units_and_metrics_match_the_cli_json(cli, tmp_path):
    import json

    d = "diagrams/closed_loop_cascade.xml"
    cli("run", d, "--metrics", "step", "--json", tmp_path / "run.json", "--out", tmp_path / "c.csv", "--quiet")
    summary = json.loads((tmp_path / "run.json").read_text())
    r = blocksim.load(d).run()
    assert r.stats["steps"] == summary["solver"]["steps"]
    assert r.stats["rhs_evals"] == summary["solver"]["rhs_evals"]
    assert r.units["x"] == "m" and r.units["time"] == "s"
    m = r.metrics("step")
    for name, value in summary["metrics"].items():
        if name in ("kind", "signal", "reference", "ref_value", "step_time_s", "step_from"):
            continue
        if value is None:
            assert m[name] is None
        else:
            assert m[name] == pytest.approx(value, rel=1e-12), name
    # An independent check of one figure: the overshoot of the step from x(0) to the
    # final reference, from the column itself.
    x, ref = r["x"], r["x_ref"][-1]
    assert m["overshoot_percent"] == pytest.approx(100 * (x.max() - ref) / (ref - x[0]), rel=1e-9)


def test_events_as_the_cli_event_log(cli, tmp_path):
    d = "diagrams/examples/bouncing_ball.xml"
    cli("run", d, "--events", tmp_path / "ev.csv", "--out", tmp_path / "c.csv", "--quiet")
    with open(tmp_path / "ev.csv", newline="") as f:
        logged = list(csv.DictReader(f))
    events = blocksim.load(d).run().events
    assert len(events) == len(logged) > 0
    for e, row in zip(events, logged):
        assert (e["block"], e["surface"], e["direction"]) == (row["block"], row["surface"], row["direction"])
        assert e["time"] == float(row["time"])


def test_parameters_list_values_units_docs_and_scopes(cli):
    d = blocksim.load("diagrams/closed_loop_cascade.xml")
    p = d.parameters
    assert p["ML"].value == 2.5 and p["ML"].unit == "kg" and p["ML"].scope == ""
    assert p["ML"].doc == "load mass (2.5, 5 or 8 in the paper)"
    assert p["Kp"].text == "126.82"
    # Every line of `blocksim check`'s parameter list is there with its value.
    out = cli("check", "diagrams/closed_loop_cascade.xml").stdout
    listed = out.split("parameters:\n")[1].split("execution order:")[0].strip().splitlines()
    for line in listed:
        name, value = line.split("=")[0].strip(), float(line.split("=")[1].split()[0])
        assert p[name].value == pytest.approx(value, rel=1e-5)
    # Subsystem instances' parameters, by PATH/NAME, evaluated in their scope.
    sub = [q for q in p.values() if q.scope == "plant"]
    assert sub and p["plant/ML"].value == 2.5 and p["plant/ML"].path == "plant/ML"
    assert blocksim.load("diagrams/closed_loop_cascade.xml", set={"ML": 8}).parameters["plant/ML"].value == 8


def test_to_pandas():
    pandas = pytest.importorskip("pandas")
    r = blocksim.load("diagrams/closed_loop_cascade.xml").run(t_end=1)
    frame = r.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == r.columns[1:]
    np.testing.assert_array_equal(frame["x"].to_numpy(), r["x"])
    np.testing.assert_array_equal(frame.index.to_numpy(), r.time)


def test_unknown_column_is_a_key_error_naming_the_columns():
    r = blocksim.load("diagrams/closed_loop_cascade.xml").run(t_end=0.1)
    with pytest.raises(KeyError, match="columns: time, X, u, x"):
        r["nope"]
    assert "x" in r and "nope" not in r and len(r) == len(r.time)
    assert not math.isnan(r.stats["solve_s"])
