"""examples/python/ run as a user would (Agg backend, output to a temp folder), so
they cannot rot; their printed figures are checked against the module's own."""

import os
import subprocess
import sys

import pytest

import blocksim

pytest.importorskip("matplotlib")  # the examples plot; without it there is nothing to check


def run_example(name, tmp_path, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "examples/python/" + name, "--out", str(tmp_path), *args],
                          capture_output=True, text=True, env=env, timeout=600)


def test_fig9(tmp_path):
    ran = run_example("fig9.py", tmp_path)
    assert ran.returncode == 0, ran.stderr
    png = tmp_path / "fig09_step_pid_vs_cascade.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000
    m = blocksim.load("diagrams/closed_loop_cascade.xml").run(set={"ML": 2.5}).metrics("step")
    assert "cascade  rise %.3f s, overshoot %.1f %%" % (m["rise_time_s"], m["overshoot_percent"]) in ran.stdout


def test_tune_and_sweep(tmp_path):
    ran = run_example("tune_and_sweep.py", tmp_path, "--max-evals", "8", "--t-end", "2")
    assert ran.returncode == 0, ran.stderr
    assert "tuned in 8 evaluations" in ran.stdout
    assert (tmp_path / "tune_and_sweep.png").stat().st_size > 10000
