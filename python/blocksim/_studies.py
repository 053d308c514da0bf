"""Diagram.sweep and Diagram.tune: `blocksim sweep` and `blocksim tune` from Python."""

from . import _core


class SweepTable(dict):
    """The sweep's table: a dict of columns (NumPy arrays; status and error as lists
    of str) in the order of `blocksim sweep --out`'s CSV, one row per run.
    threads and wall_s say how it ran."""

    threads = 1
    wall_s = 0.0

    def __len__(self):
        return len(self["run"])

    def to_pandas(self):
        try:
            import pandas
        except ImportError as e:
            raise ImportError("SweepTable.to_pandas() needs pandas (Debian: apt install python3-pandas)") from e
        return pandas.DataFrame(dict(self))


def sweep(self, grid=None, monte_carlo=0, distributions=None, seed=1, metrics=None, signal="x", ref="x_ref",
          jobs=0, set=None, as_pandas=False, **options):
    """Runs the diagram over every combination of `grid` values ({name: [values]}),
    times `monte_carlo` samples of `distributions` ({name: ("normal", mean, sigma) or
    ("uniform", low, high)}, drawn from `seed`), on `jobs` threads (0: one per core),
    as `blocksim sweep`. metrics: None, "step" or "tracking" (of signal against ref).
    Keyword options as run's (t_end, rtol, ...) apply to every run. The GIL is
    released while it runs. Returns a SweepTable (or a DataFrame with as_pandas)."""
    study = {"grid": grid or {}, "monte_carlo": monte_carlo, "distributions": distributions or {}, "seed": seed,
             "metrics": metrics or "", "signal": signal, "ref": ref, "jobs": jobs}
    columns, threads, wall = self._sweep(set, study, options)
    table = SweepTable(columns)
    table.threads, table.wall_s = threads, wall
    return table.to_pandas() if as_pandas else table


class TuneResult:
    """What tune found: best ({name: value}) and its objective value, the start point
    and its value, evaluations, the stop reason and per experiment (label, start, best)."""

    def __init__(self, answer):
        self.__dict__.update(answer)

    def __repr__(self):
        return "TuneResult(value=%r, best=%r, evaluations=%r)" % (self.value, self.best, self.evaluations)


def tune(self, vary, objective="itae", experiments=None, combine="sum", local="bobyqa", global_method=None,
         max_evals=150, global_evals=0, xtol=1e-4, seed=1, error="e", signal="x", ref="x_ref", max_overshoot=10.0,
         max_settling=2.0, max_ess=1e-3, jobs=0, set=None, **options):
    """Minimises `objective` (ise, iae, itae, rmse of the logged `error`, or step-spec of
    signal against ref) over vary = {name: (low, high) or (low, high, start)}, as
    `blocksim tune`. experiments: a list of dicts of overrides, each optionally with
    "diagram", "objective", "error", "weight" and "t_end" (default: the diagram as it
    is); combine "sum" or "max" of the weighted values. Keyword options as run's apply
    to every run. Releases the GIL. Returns a TuneResult; SolverError (e.result the
    TuneResult) when no point was feasible."""
    study = {"vary": vary, "objective": objective, "experiments": list(experiments or []), "combine": combine,
             "local": local, "global_method": global_method or "", "max_evals": max_evals,
             "global_evals": global_evals, "xtol": xtol, "seed": seed, "error": error, "signal": signal, "ref": ref,
             "max_overshoot": max_overshoot, "max_settling": max_settling, "max_ess": max_ess, "jobs": jobs}
    result = TuneResult(self._tune(set, study, options))
    if not result.feasible:
        first = next((x["error"] for x in result.experiments if x["error"]), "?")
        e = _core.SolverError("no feasible point found: every simulation failed (first: %s)" % first)
        e.result = result
        raise e
    return result
