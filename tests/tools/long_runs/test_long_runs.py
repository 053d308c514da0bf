"""Long runs as a user meets them (docs/outputs.md): binary outputs read back with
h5py and scipy.io.loadmat against the CSV of the same run, and SIGINT/SIGTERM sent
at each phase (solve, write, plot; sweep and tune), each phase reached by waiting
for what the command prints or writes there, never by sleeping. Every test works in
a folder of its own (pytest's tmp_path), TMPDIR included, so leftovers are seen."""
import csv
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import h5py
import numpy as np
import pytest
import scipy.io

BLOCKSIM = os.environ["BLOCKSIM_COMMAND"]

# x' = K sin(2 pi t): x = K (1 - cos(2 pi t)) / (2 pi); e is K sin.
DIAGRAM = """<diagram name="longrun">
  <parameters><param name="K" value="1"/></parameters>
  <block type="Sine" name="u" amplitude="1" frequency="1"/>
  <block type="Gain" name="g" K="K"/>
  <block type="Integrator" name="x"/>
  <connect from="u.y" to="g"/>
  <connect from="g" to="x"/>
  <log signal="g" as="e" unit="m/s"/>
  <log signal="x" as="x" unit="m"/>
  <simulation t_end="{t_end}" output_interval="{dt}"/>
</diagram>
"""


def diagram(folder, t_end=1.0, dt=1e-3):
    path = folder / "longrun.xml"
    path.write_text(DIAGRAM.format(t_end=t_end, dt=dt))
    return str(path)


def environment(folder):
    env = dict(os.environ)
    env["TMPDIR"] = str(folder)  # gnuplot's script and log go here, where the test looks
    return env


def run(args, folder, **kw):
    return subprocess.run([BLOCKSIM] + args, cwd=folder, env=environment(folder), capture_output=True, text=True,
                          timeout=120, **kw)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    return header, np.array([[float(v) for v in r] for r in rows[1:]])


def leftovers(folder):
    """Temporary files of any of blocksim's writers."""
    return sorted(p.name for p in folder.rglob("*") if ".tmp" in p.name or p.name.startswith("blocksim-"))


def run_as_csv_and(folder, out):
    """The same run written as a.csv and as `out`: the CSV's header and rows."""
    d = diagram(folder)
    for target in ("a.csv", out):
        r = run(["run", d, "--out", target, "-q"], folder)
        assert r.returncode == 0, r.stderr
    return read_csv(folder / "a.csv")


def test_hdf5_output_holds_the_csv_rows_units_and_summary(tmp_path):
    header, rows = run_as_csv_and(tmp_path, "a.h5")
    with h5py.File(tmp_path / "a.h5", "r") as f:
        for c, name in enumerate(header):
            np.testing.assert_array_equal(f[name][:], rows[:, c])  # the same doubles, bit for bit
        assert f["x"].attrs["unit"] == "m" and f["time"].attrs["unit"] == "s"
        assert f["x"].chunks is not None and f["x"].compression == "gzip"
        summary = json.loads(f.attrs["summary"])
    assert summary["status"] == "ok" and summary["simulation"]["rows"] == len(rows) == 1001
    # Against the analytic solution, as a check that the columns are not swapped.
    t = rows[:, 0]
    np.testing.assert_allclose(rows[:, 2], (1 - np.cos(2 * np.pi * t)) / (2 * np.pi), atol=2e-4)  # rtol 1e-3
    assert leftovers(tmp_path) == []


def test_mat_output_reads_with_loadmat(tmp_path):
    header, rows = run_as_csv_and(tmp_path, "a.mat")
    m = scipy.io.loadmat(tmp_path / "a.mat")
    for c, name in enumerate(header):
        np.testing.assert_array_equal(m[name].ravel(), rows[:, c])
    assert str(m["units"]["x"][0, 0][0]) == "m"
    assert json.loads(str(m["summary"][0]))["status"] == "ok"


def test_long_mat_output_is_streamed_as_v73(tmp_path):
    # 3 columns x 1.5 million rows = 36 MB of doubles, over the 32 MB that v5 gathers.
    d = diagram(tmp_path, t_end=150.0, dt=1e-4)
    r = run(["run", d, "--out", "long.mat", "-q"], tmp_path)
    assert r.returncode == 0, r.stderr
    with h5py.File(tmp_path / "long.mat", "r") as f:  # v7.3 is HDF5 inside
        t = f["time"][:].ravel()
        x = f["x"][:].ravel()
    assert len(t) == 1500001 and t[-1] == 150.0
    np.testing.assert_allclose(x[::100000], (1 - np.cos(2 * np.pi * t[::100000])) / (2 * np.pi), atol=1e-3)


def test_units_row_and_plot_range(tmp_path):
    d = diagram(tmp_path)
    r = run(["run", d, "--out", "u.csv", "--units-row", "--plot", "p.png", "--plot-range", "0.2:0.4", "-q"], tmp_path)
    assert r.returncode == 0, r.stderr
    lines = (tmp_path / "u.csv").read_text().splitlines()
    assert lines[0] == "time,e,x" and lines[1] == "s,m/s,m" and len(lines) == 1003
    assert r.stderr == ""  # not a terminal and no --progress: no progress
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    bad = run(["run", d, "--plot", "p.png", "--plot-range", "0.4:0.2"], tmp_path)
    assert bad.returncode == 2 and "--plot-range '0.4:0.2'" in bad.stderr


def start(args, folder):
    return subprocess.Popen([BLOCKSIM] + args, cwd=folder, env=environment(folder), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def wait_for_line(proc, text):
    """Reads stderr until a line holding `text`; the lines read so far."""
    seen = []
    for line in proc.stderr:
        seen.append(line)
        if text in line:
            return seen
    raise AssertionError("the command ended without printing %r:\n%s" % (text, "".join(seen)))


def check_complete_csv(path):
    text = Path(path).read_text()
    assert text.endswith("\n")
    header, rows = read_csv(path)
    assert header == ["time", "e", "x"] and rows.shape[1] == 3
    return rows


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_during_the_solve_keeps_the_rows_so_far(tmp_path, sig, code):
    d = diagram(tmp_path, t_end=4e4, dt=1e-3)  # 4e7 rows, half a minute or more: the signal comes well before the end
    proc = start(["run", d, "--out", "c.csv", "--json", "c.json", "--progress"], tmp_path)
    wait_for_line(proc, "progress: t =")
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    rows = check_complete_csv(tmp_path / "c.csv")
    summary = json.loads((tmp_path / "c.json").read_text())
    assert summary["status"] == "interrupted" and summary["interrupted"]["phase"] == "solve"
    assert summary["interrupted"]["time"] == rows[-1, 0] and 0 < rows[-1, 0] < 4e4
    assert summary["simulation"]["rows"] == len(rows)
    assert np.all(np.diff(rows[:, 0]) > 0)
    assert leftovers(tmp_path) == []


def test_signal_during_the_solve_of_an_hdf5_run_leaves_a_valid_file(tmp_path):
    d = diagram(tmp_path, t_end=4e4, dt=1e-3)
    proc = start(["run", d, "--out", "c.h5", "--progress"], tmp_path)
    wait_for_line(proc, "progress: t =")
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=60)
    assert proc.returncode == 130
    with h5py.File(tmp_path / "c.h5", "r") as f:
        t = f["time"][:]
        summary = json.loads(f.attrs["summary"])
    assert summary["status"] == "interrupted" and summary["interrupted"]["time"] == t[-1] and len(t) > 1
    assert leftovers(tmp_path) == []


def test_signal_after_the_solve_finishes_the_file_then_stops(tmp_path):
    # Sent when the write begins: the file is finished whole (a signal never cuts it
    # short), then the command stops before the plot: no PNG, exit 130.
    d = diagram(tmp_path, t_end=2.0, dt=1e-3)
    proc = start(["run", d, "--out", "w.csv", "--json", "w.json", "--plot", "w.png", "--progress"], tmp_path)
    wait_for_line(proc, "progress: writing")
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=60)
    summary = json.loads((tmp_path / "w.json").read_text())
    if proc.returncode == 0:  # the whole command finished before the signal landed
        pytest.skip("the signal came after the end")
    assert proc.returncode == 130
    assert summary["status"] == "interrupted" and summary["interrupted"]["phase"] in ("write", "plot")
    assert len(check_complete_csv(tmp_path / "w.csv")) == 2001
    assert not (tmp_path / "w.png").exists()
    assert leftovers(tmp_path) == []


def fake_gnuplot(folder):
    """A gnuplot that records its pid and waits forever: the plot phase, held open."""
    bin_dir = folder / "bin"
    bin_dir.mkdir()
    script = bin_dir / "gnuplot"
    script.write_text("#!/bin/sh\necho $$ > %s/gnuplot.pid.part && mv %s/gnuplot.pid.part %s/gnuplot.pid\n"
                      "exec sleep 300\n" % (folder, folder, folder))
    script.chmod(0o755)
    return bin_dir


def test_signal_during_the_plot_kills_gnuplot_and_keeps_the_csv(tmp_path):
    d = diagram(tmp_path, t_end=2.0, dt=1e-3)
    env = environment(tmp_path)
    env["PATH"] = "%s:%s" % (fake_gnuplot(tmp_path), env["PATH"])
    proc = subprocess.Popen([BLOCKSIM, "run", d, "--out", "p.csv", "--json", "p.json", "--plot", "p.png"],
                            cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    pid_file = tmp_path / "gnuplot.pid"
    deadline = time.monotonic() + 60
    while not pid_file.exists():  # appears once gnuplot runs (renamed into place whole)
        assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
        time.sleep(0.01)
    gnuplot = int(pid_file.read_text())
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    with pytest.raises(ProcessLookupError):  # killed and reaped: not even a zombie
        os.kill(gnuplot, 0)
    summary = json.loads((tmp_path / "p.json").read_text())
    assert summary["status"] == "interrupted" and summary["interrupted"]["phase"] == "plot"
    assert len(check_complete_csv(tmp_path / "p.csv")) == 2001
    assert not (tmp_path / "p.png").exists()
    pid_file.unlink()
    assert leftovers(tmp_path) == []


def test_signal_during_a_sweep_keeps_the_finished_runs_and_resumes(tmp_path):
    d = diagram(tmp_path, t_end=400.0, dt=1e-3)  # each run a second or more
    args = ["sweep", d, "--grid", "K=1,2,3,4,5,6", "--jobs", "1", "--out", "s.csv", "--keep-runs", "runs"]
    proc = start(args, tmp_path)
    deadline = time.monotonic() + 60
    while not (tmp_path / "runs" / "run_0000.csv").exists():
        assert proc.poll() is None and time.monotonic() < deadline
        time.sleep(0.01)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    with open(tmp_path / "s.csv") as f:
        status = {int(r["run"]): r["status"] for r in csv.DictReader(f)}
    assert status[0] == "ok" and "interrupted" in status.values() and len(status) == 6
    assert (tmp_path / "s.csv.journal").exists()
    kept = sorted(p.name for p in (tmp_path / "runs").iterdir())
    assert kept == ["run_%04d.csv" % i for i in sorted(i for i, s in status.items() if s == "ok")]
    assert leftovers(tmp_path) == []
    done = run(args[:2] + ["--grid", "K=1,2,3,4,5,6", "--jobs", "2", "--out", "s.csv", "--resume", "-q"],
               tmp_path, )
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "s.csv") as f:
        assert [r["status"] for r in csv.DictReader(f)] == ["ok"] * 6


def test_signal_during_tune_keeps_the_best_so_far(tmp_path):
    d = diagram(tmp_path, t_end=100.0, dt=1e-3)
    proc = start(["tune", d, "--vary", "K=0.1:2:1", "--objective", "ise", "--error", "e", "--max-evals", "200",
                  "--jobs", "1", "--out", "best.xml", "--json", "t.json"], tmp_path)
    wait_for_line(proc, "tune: eval 2/")
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err
    result = json.loads((tmp_path / "t.json").read_text())
    assert result["status"] == "interrupted" and 2 <= result["evaluations"] < 200
    assert "K" in (tmp_path / "best.xml").read_text()
    assert leftovers(tmp_path) == []


def test_signal_during_fit_keeps_the_best_so_far(tmp_path):
    d = diagram(tmp_path, t_end=100.0, dt=1e-3)
    r = run(["run", d, "--set", "K=1.5", "--out", "data.csv", "-q"], tmp_path)  # the data: K = 1.5
    assert r.returncode == 0, r.stderr
    proc = start(["fit", d, "--vary", "K=0.1:2:1", "--data", "data.csv", "--match", "x=x", "--global", "direct",
                  "--global-evals", "100", "--jobs", "1", "--out", "best.xml", "--json", "f.json", "--plot", "plots"],
                 tmp_path)
    seen = wait_for_line(proc, "fit: eval 3/")
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    err = "".join(seen) + err
    assert proc.returncode == 130, err
    assert "fit interrupted (SIGINT) after" in err
    result = json.loads((tmp_path / "f.json").read_text())
    assert result["status"] == "interrupted" and 3 <= result["runs"] < 100
    [k] = result["parameters"]
    assert 0.1 <= k["estimate"] <= 2 and k["standard_error"] is None
    # The estimate is the best point run: its cost is the least the progress lines show.
    costs = [float(line.split(" = ")[1].split(",")[0]) for line in err.splitlines() if "fit: eval" in line]
    assert result["cost"] <= min(costs) * (1 + 1e-5)
    assert 'name="K"' in (tmp_path / "best.xml").read_text()
    assert not (tmp_path / "plots").exists()
    assert leftovers(tmp_path) == []


def test_sweep_keeps_runs_in_hdf5_and_plots_the_family(tmp_path):
    d = diagram(tmp_path)
    r = run(["sweep", d, "--grid", "K=1,2", "--out", "s.csv", "--keep-runs", "runs", "--runs-format", "h5", "-q"],
            tmp_path)
    assert r.returncode == 0, r.stderr
    for i, k in enumerate([1, 2]):
        with h5py.File(tmp_path / "runs" / ("run_%04d.h5" % i), "r") as f:
            np.testing.assert_allclose(f["x"][-1], 0, atol=1e-4 * k)  # a whole period: x returns to 0
            np.testing.assert_allclose(f["e"][250], k, rtol=1e-9)  # K sin(pi/2) at t = 0.25
            assert f.attrs["parameters"] == "K=%d" % k
    r = run(["sweep", d, "--grid", "K=1,2", "--out", "s2.csv", "--keep-runs", "runs2", "--plot", "f.png",
             "--plot-signal", "x", "-q"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"


def test_progress_on_a_terminal_is_one_refreshed_line(tmp_path):
    import pty
    d = diagram(tmp_path, t_end=3000.0, dt=1e-3)  # 3e6 rows: well over the first half second
    master, slave = pty.openpty()
    # Without -q: --quiet prints nothing on success, the progress line included.
    proc = subprocess.Popen([BLOCKSIM, "run", d, "--out", "t.csv"], cwd=tmp_path, env=environment(tmp_path),
                            stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    shown = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the other end closed
            break
        if not chunk:
            break
        shown += chunk
    assert proc.wait(timeout=120) == 0
    text = shown.decode()
    assert "\rblocksim: t = " in text and " steps, " in text and "s/s, ETA " in text
    assert "\n" not in text  # one line, refreshed in place and erased at the end
