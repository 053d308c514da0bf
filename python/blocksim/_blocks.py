"""Blocks written in Python (docs/python.md, "Python blocks").

A block declares its ports and states in its constructor, as a C++ block does
(framework/block.h), and computes on NumPy views of the engine's buffers:

    class Gain2(blocksim.Block):
        "y = K*u, written in Python."
        parameters = {"K": ("2", "-", "gain")}     # name: (default, unit, doc)

        def __init__(self, params):
            super().__init__(params)
            self.u = self.declare_input("u")            # width 1; None: inherited
            self.y = self.declare_output("y", feedthrough=True)

        def outputs(self, ctx):
            ctx.output(self.y)[:] = self.params["K"] * ctx.input(self.u)

    blocksim.register_block("Gain2", Gain2)   # then <block type="Gain2" K="3" .../>

Every call from the engine takes the GIL: a sweep with jobs > 1 is safe, but its
Python blocks run one at a time.
"""

import inspect

from . import _core

_classes = {}  # type name -> class; looked up at every construction


class Block:
    """Base of Python blocks: subclass it, declare in __init__, override outputs (and
    derivatives when there are states)."""

    parameters = {}

    def __init__(self, params=None):
        self.params = dict(params or {})
        self._declarations = []
        self._counts = {"input": 0, "output": 0, "state": 0}

    def _declare(self, kind, *fields):
        self._declarations.append((kind,) + fields)
        self._counts[kind] += 1
        return self._counts[kind] - 1

    def declare_input(self, name, width=1, unit=""):
        """An input port of `width` elements (None: the connected signal's); its index."""
        return self._declare("input", name, width, unit)

    def declare_output(self, name, width=1, feedthrough=True, unit=""):
        """An output port; feedthrough: True (depends on every input in the same
        instant), False (on states only: breaks loops) or a list of input ports."""
        if not isinstance(feedthrough, bool):
            feedthrough = [int(p) for p in feedthrough]
        return self._declare("output", name, int(width), feedthrough, unit)

    def declare_state(self, name, initial=0.0, width=1, nominal=1.0, unit=""):
        """A continuous state of `width` elements, each starting at `initial`; nominal
        is its magnitude for the solver's absolute tolerance."""
        return self._declare("state", name, float(initial), int(width), float(nominal), unit)

    def outputs(self, ctx):
        """Write every output (ctx.output(port)[:] = ...) from ctx.time, ctx.input(port)
        and ctx.state(s)."""

    def derivatives(self, ctx):
        """Write d/dt of every state (ctx.derivative(s)[:] = ...)."""
        raise NotImplementedError(type(self).__name__ + " declares states but no derivatives()")


def _parameter_schema(cls):
    schema = []
    for name, spec in cls.parameters.items():
        spec = spec if isinstance(spec, tuple) else (spec,)
        default, unit, doc = (tuple(spec) + (None, "", ""))[:3]
        schema.append((name, "" if default is None else str(default), unit or "", doc or ""))
    return schema


def _create_block(type_name, params):
    return _classes[type_name](params)


def register_block(name, cls):
    """Makes `cls` (a Block subclass) the block type `name` for every diagram loaded
    afterwards. Registering the same name again replaces the class, if its parameters
    are the same (a notebook cell run twice)."""
    if not (inspect.isclass(cls) and issubclass(cls, Block)):
        raise TypeError("register_block: %r is not a subclass of blocksim.Block" % (cls,))
    schema = _parameter_schema(cls)
    if name in _classes:
        if _parameter_schema(_classes[name]) != schema:
            raise _core.InputError("block type '%s' is registered already with other parameters" % name)
        _classes[name] = cls
        return
    doc = (inspect.getdoc(cls) or "a block written in Python").splitlines()[0]
    _core._register_block(name, schema, doc, _create_block)
    _classes[name] = cls
