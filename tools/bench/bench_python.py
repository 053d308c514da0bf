#!/usr/bin/env python3
"""What the Python door costs (docs/python.md, "Performance"). Three figures:

1. Call overhead on E2 cascade (diagrams/closed_loop_cascade.xml): d.run()'s wall and
   CPU time against the CLI's solve_s from `blocksim run --json`, and the time spent
   outside the engine (wall - load_s - solve_s of the same run). Target: within 5 %.
2. A Python block against its C++ twin (Gain2 + PyIntegrator against Gain +
   Integrator in one loop): the cost per evaluation of a Python hook.
3. A sweep on 1 and 2 threads (printed, not asserted: the machine may be shared).

    PYTHONPATH=build/python python3 tools/bench/bench_python.py [--reps N] [--cli build/bin/blocksim]
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import blocksim

ROOT = pathlib.Path(__file__).resolve().parents[2]
E2 = str(ROOT / "diagrams" / "closed_loop_cascade.xml")
sys.path.insert(0, str(ROOT / "python" / "tests"))
from test_blocks import LOOP  # noqa: E402  (registers Gain2 and PyIntegrator, the twins)


def best(values):
    # The fastest of the repetitions: on a shared machine the others mostly measure
    # the other processes.
    return min(values)


def cli_solve_seconds(cli, reps, tmp):
    solve = []
    for _ in range(reps):
        subprocess.run([cli, "run", E2, "--json", tmp / "e2.json", "--out", tmp / "e2.csv", "--quiet"], check=True)
        solve.append(json.loads((tmp / "e2.json").read_text())["wall_s"]["solve"])
    return best(solve)


def python_run_seconds(reps):
    d = blocksim.load(E2)
    d.run()  # warm: the first run pays for page faults and caches
    wall, cpu, load, solve, outside = [], [], [], [], []
    for _ in range(reps):
        w0, c0 = time.perf_counter(), time.process_time()
        r = d.run()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
        load.append(r.stats["load_s"])
        solve.append(r.stats["solve_s"])
        outside.append(wall[-1] - load[-1] - solve[-1])  # of the same run
    return best(wall), best(cpu), best(load), best(solve), best(outside)


def per_evaluation_cost(tmp):
    costs = {}
    for label, gain, integrator in (("C++", "Gain", "Integrator"), ("Python", "Gain2", "PyIntegrator")):
        path = tmp / ("twin_%s.xml" % gain)
        path.write_text(LOOP.format(gain=gain, integrator=integrator))
        d = blocksim.load(str(path))
        d.run()
        r = min((d.run() for _ in range(3)), key=lambda r: r.stats["solve_s"])
        costs[label] = (r.stats["solve_s"], r.stats["rhs_evals"])
    return costs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=10)
    parser.add_argument("--cli", default=os.environ.get("BLOCKSIM_COMMAND", str(ROOT / "build" / "bin" / "blocksim")))
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        tmp = pathlib.Path(folder)
        cli_solve = cli_solve_seconds(args.cli, args.reps, tmp)
        wall, cpu, load, solve, outside = python_run_seconds(args.reps)
        print("E2 cascade, fastest of %d runs:" % args.reps)
        print("  CLI  solve_s                 %8.4f s" % cli_solve)
        print("  d.run() wall / CPU           %8.4f s / %.4f s (load %.4f s inside)" % (wall, cpu, load))
        print("  d.run() solve_s              %8.4f s (%+.1f %% against the CLI's)" % (solve, 100 * (solve / cli_solve - 1)))
        print("  outside the engine           %8.5f s = %.2f %% of solve_s (target: within 5 %%)" % (
            outside, 100 * outside / solve))

        costs = per_evaluation_cost(tmp)
        (cs, cn), (ps, pn) = costs["C++"], costs["Python"]
        print("Python block vs C++ twin (Gain2 + PyIntegrator vs Gain + Integrator, %d rhs evaluations):" % pn)
        print("  solve_s C++ %.4f s, Python %.4f s: %.2f us more per model evaluation (3 Python hook calls)"
              % (cs, ps, 1e6 * (ps / pn - cs / cn)))

        d = blocksim.load(E2)
        grid = {"ML": [2.5, 5, 8, 2.5, 5, 8]}
        for jobs in (1, 2):
            c0 = time.process_time()
            t = d.sweep(grid=grid, t_end=5, jobs=jobs)
            cpu = time.process_time() - c0
            # CPU over wall above 1: the runs' threads were on more than one core at once.
            print("sweep of %d runs on %d thread%s: %.3f s, CPU/wall %.2f" % (
                len(t), t.threads, "" if jobs == 1 else "s", t.wall_s, cpu / t.wall_s))


if __name__ == "__main__":
    main()
