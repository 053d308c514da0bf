#!/usr/bin/env python3
"""The paper's Fig. 9 from Python: the step response x_ref = 0.35 m from x(0) = 0.25 m
with ML = 2.5 kg (experiment E2, MODEL.md), cascade against classical PID, position
(top) and valve voltage (bottom) over 10 s, as `blocksim reproduce-paper` draws it
(docs/paper.md). Also prints the step metrics of both.

    python3 examples/python/fig9.py [--out DIR]     # writes DIR/fig09_step_pid_vs_cascade.png
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt  # noqa: E402

import blocksim  # noqa: E402

DIAGRAMS = pathlib.Path(__file__).resolve().parents[2] / "diagrams"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder for the PNG (default out/)")
    parser.add_argument("--diagrams", default=str(DIAGRAMS), help="the shipped diagrams folder")
    args = parser.parse_args()

    runs = {}
    for controller in ("cascade", "pid"):
        d = blocksim.load(pathlib.Path(args.diagrams) / ("closed_loop_%s.xml" % controller))
        runs[controller] = d.run(set={"ML": 2.5})
        m = runs[controller].metrics("step")
        print("%-8s rise %.3f s, overshoot %.1f %%, settling %s" % (
            controller, m["rise_time_s"], m["overshoot_percent"],
            "%.2f s" % m["settling_time_s"] if m["settling_time_s"] is not None else "never"))

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    cascade, pid = runs["cascade"], runs["pid"]
    top.plot(cascade.time, cascade["x_ref"], "k--", label="x_ref")
    top.plot(cascade.time, cascade["x"], label="x cascade")
    top.plot(pid.time, pid["x"], label="x PID")
    top.set_ylabel("x [m]")
    bottom.plot(cascade.time, cascade["u"], label="u cascade")
    bottom.plot(pid.time, pid["u"], label="u PID")
    bottom.set_ylabel("u [V]")
    bottom.set_xlabel("t [s]")
    for ax in (top, bottom):
        ax.set_xlim(0, 10)
        ax.grid(True)
        ax.legend(loc="best")
    fig.suptitle("Fig. 9: step response, ML = 2.5 kg: cascade vs classical PID")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "fig09_step_pid_vs_cascade.png", dpi=100)
    print("->", out / "fig09_step_pid_vs_cascade.png")


if __name__ == "__main__":
    main()
