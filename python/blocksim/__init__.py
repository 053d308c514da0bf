"""blocksim from Python: load a diagram, run, sweep and tune it, get NumPy results,
and write blocks in Python.

    import blocksim
    d = blocksim.load("diagrams/closed_loop_cascade.xml")
    r = d.run(set={"ML": 5}, t_end=10, rtol=1e-8)
    r.time, r["x"]                 # read-only NumPy views, no copies
    r.metrics("step")              # rise, settling, overshoot ... of x towards x_ref
    table = d.sweep(grid={"ML": [2.5, 5, 8]}, metrics="step", jobs=2)
    best = d.tune(vary={"Kp": (50, 300)}, objective="itae")

docs/python.md is the manual.
"""

from ._core import (  # noqa: F401  (the public names)
    Context,
    Diagram,
    Error,
    Failure,
    InputError,
    Parameter,
    Result,
    SolverError,
    __version__,
    block_types,
)
from . import _core
from ._blocks import Block, register_block  # noqa: F401
from ._studies import SweepTable, TuneResult  # noqa: F401
from ._studies import sweep as _sweep, tune as _tune

__all__ = [
    "Block", "Context", "Diagram", "Error", "Failure", "InputError", "Parameter", "Result",
    "SolverError", "SweepTable", "TuneResult", "block_types", "load", "loads", "register_block",
]


def load(path, set=None):
    """The diagram at `path` (as `blocksim run PATH`); set: {name: value} overrides for
    every run (as --set). Reads it once to report bad input here: InputError with the
    CLI's FILE:LINE message."""
    d = Diagram._from_file(str(path))
    for name, value in (set or {}).items():
        d.set(name, value)
    d.parameters  # noqa: B018  reads and checks the diagram now
    return d


def loads(xml, name="diagram.xml", set=None):
    """A diagram from an XML string; `name` stands for the file in messages and anchors
    relative <include>s. Sweeps and tuning need a file (load)."""
    d = Diagram._from_string(xml, name)
    for key, value in (set or {}).items():
        d.set(key, value)
    d.parameters  # noqa: B018
    return d


def _to_pandas(self):
    """The rows as a pandas DataFrame indexed by time (a copy); ImportError without pandas."""
    try:
        import pandas
    except ImportError as e:
        raise ImportError("Result.to_pandas() needs pandas (Debian: apt install python3-pandas)") from e
    columns = {name: self[name] for name in self.columns[1:]}
    frame = pandas.DataFrame(columns, index=pandas.Index(self.time, name="time"))
    frame.attrs["units"] = self.units
    return frame


Result.to_pandas = _to_pandas
Diagram.sweep = _sweep
Diagram.tune = _tune
