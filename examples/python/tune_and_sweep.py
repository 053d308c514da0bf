#!/usr/bin/env python3
"""Tune, then sweep, from Python: tune the cascade's position gains Kp and Kd for the
integral of time-weighted absolute error (ITAE) over two loads, then sweep the load
mass with the tuned gains on two threads and compare step metrics with the paper's
gains (Table 1). Plots the settling time against the load.

    python3 examples/python/tune_and_sweep.py [--out DIR] [--max-evals N]
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import blocksim  # noqa: E402

DIAGRAMS = pathlib.Path(__file__).resolve().parents[2] / "diagrams"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out")
    parser.add_argument("--diagrams", default=str(DIAGRAMS))
    parser.add_argument("--max-evals", type=int, default=40, help="tuning budget (default 40)")
    parser.add_argument("--t-end", type=float, default=4.0, help="length of every run [s] (default 4)")
    args = parser.parse_args()

    d = blocksim.load(pathlib.Path(args.diagrams) / "closed_loop_cascade.xml")
    tuned = d.tune(vary={"Kp": (50, 300), "Kd": (5, 40)}, objective="itae",
                   experiments=[{"ML": 2.5}, {"ML": 8}], max_evals=args.max_evals, t_end=args.t_end, jobs=2)
    print("tuned in %d evaluations: ITAE %.4g -> %.4g, %s" % (
        tuned.evaluations, tuned.start_value, tuned.value,
        ", ".join("%s = %.4g" % kv for kv in tuned.best.items())))

    masses = [2.5, 4, 5, 6.5, 8]
    tables = {
        "Table 1 gains": d.sweep(grid={"ML": masses}, metrics="step", t_end=args.t_end, jobs=2),
        "tuned gains": d.sweep(grid={"ML": masses}, metrics="step", t_end=args.t_end, jobs=2, set=tuned.best),
    }
    print("%-14s %6s %12s %12s" % ("", "ML [kg]", "overshoot %", "settling [s]"))
    for label, table in tables.items():
        for i in range(len(table)):
            print("%-14s %6.1f %12.2f %12.3f" % (label, table["ML"][i], table["overshoot_percent"][i],
                                                table["settling_time"][i]))

    fig, ax = plt.subplots(figsize=(6, 4))
    for label, table in tables.items():
        ax.plot(table["ML"], table["settling_time"], "o-", label=label)
    ax.set_xlabel("ML [kg]")
    ax.set_ylabel("2 % settling time [s]")
    ax.grid(True)
    ax.legend()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "tune_and_sweep.png", dpi=100)
    print("->", out / "tune_and_sweep.png")


if __name__ == "__main__":
    main()
