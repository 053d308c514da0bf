"""Python blocks against their C++ twins; errors in them; safety in parallel sweeps."""

import numpy as np
import pytest

import blocksim


class Gain2(blocksim.Block):
    """y = K*u, in Python (the twin of Gain)."""

    parameters = {"K": ("1", "-", "gain")}

    def __init__(self, params):
        super().__init__(params)
        self.k = params["K"]
        self.u = self.declare_input("u", width=None)
        self.y = self.declare_output("y", feedthrough=True)

    def outputs(self, ctx):
        ctx.output(self.y)[:] = self.k * ctx.input(self.u)


class PyIntegrator(blocksim.Block):
    """dx/dt = u, y = x (the twin of Integrator without limits)."""

    parameters = {"x0": ("0", "-", "initial state")}

    def __init__(self, params):
        super().__init__(params)
        self.u = self.declare_input("u")
        self.x = self.declare_state("x", initial=params["x0"])
        self.y = self.declare_output("y", feedthrough=False)

    def outputs(self, ctx):
        ctx.output(self.y)[:] = ctx.state(self.x)

    def derivatives(self, ctx):
        ctx.derivative(self.x)[:] = ctx.input(self.u)


class Faulty(blocksim.Block):
    parameters = {"K": ("1", "-", "unused")}

    def __init__(self, params):
        super().__init__(params)
        self.u = self.declare_input("u")
        self.y = self.declare_output("y")

    def outputs(self, ctx):
        if ctx.time > 0.5:
            raise ZeroDivisionError("deliberately at t > 0.5")
        ctx.output(self.y)[:] = ctx.input(self.u)


blocksim.register_block("Gain2", Gain2)
blocksim.register_block("PyIntegrator", PyIntegrator)
blocksim.register_block("Faulty", Faulty)

LOOP = """<?xml version="1.0"?>
<diagram name="loop" version="1">
  <parameters><param name="K" value="3" unit="-" doc="gain"/></parameters>
  <block type="Sine" name="src" frequency="0.5"/>
  <block type="{gain}" name="g" K="K"/>
  <block type="Sum" name="e" signs="+-"/>
  <block type="{integrator}" name="x" x0="0.2"/>
  <connect from="src.y" to="e.in1"/>
  <connect from="x" to="e.in2"/>
  <connect from="e" to="g"/>
  <connect from="g" to="x"/>
  <log signal="x" as="x"/>
  <log signal="g" as="g"/>
  <simulation t_end="5" rtol="1e-8" output_interval="0.01" jacobian="fd"/>
</diagram>
"""


def write(tmp_path, gain, integrator):
    path = tmp_path / ("%s_%s.xml" % (gain, integrator))
    path.write_text(LOOP.format(gain=gain, integrator=integrator))
    return str(path)


def test_python_blocks_match_their_cpp_twins(tmp_path):
    cpp = blocksim.load(write(tmp_path, "Gain", "Integrator")).run()
    py = blocksim.load(write(tmp_path, "Gain2", "PyIntegrator")).run()
    assert len(py) == len(cpp)
    for name in ("x", "g"):
        np.testing.assert_allclose(py[name], cpp[name], rtol=0, atol=1e-12)
    assert py.stats["steps"] == cpp.stats["steps"]


def test_python_block_parameters_and_registry(tmp_path):
    assert "Gain2" in blocksim.block_types()
    r = blocksim.load(write(tmp_path, "Gain2", "Integrator")).run(set={"K": 5}, t_end=0.1)
    assert r.parameters["K"] == 5
    # e(0) = sin(0) - 0.2; g = K*e.
    assert r["g"][0] == pytest.approx(5 * (0 - 0.2), abs=1e-15)
    blocksim.register_block("Gain2", Gain2)  # again, the same parameters: fine
    with pytest.raises(blocksim.InputError, match="exists already"):
        blocksim.register_block("Gain", Gain2)
    with pytest.raises(TypeError):
        blocksim.register_block("NotABlock", object)


def test_exception_in_a_hook_is_a_solver_failure_with_the_python_error(tmp_path):
    path = write(tmp_path, "Faulty", "Integrator")
    with pytest.raises(blocksim.SolverError, match="Python block Faulty.outputs: ZeroDivisionError") as e:
        blocksim.load(path).run()
    r = e.value.result
    assert 0.4 < e.value.time <= 0.52 and r.time[-1] <= 0.5


def test_exception_in_a_constructor_is_input_error_naming_the_block(tmp_path):
    class Broken(blocksim.Block):
        parameters = {"K": "1"}

        def __init__(self, params):
            raise ValueError("no")

    blocksim.register_block("Broken", Broken)
    path = write(tmp_path, "Broken", "Integrator")
    with pytest.raises(blocksim.InputError, match=r":5: error: block 'g' \(Broken\): .*ValueError: no"):
        blocksim.load(path)


def test_sweep_with_python_blocks_on_two_threads_is_safe_and_deterministic(tmp_path):
    d = blocksim.load(write(tmp_path, "Gain2", "PyIntegrator"))
    grid = {"K": [1, 2, 3, 4]}
    one = d.sweep(grid=grid, metrics="tracking", signal="x", ref="g", jobs=1, t_end=1)
    two = d.sweep(grid=grid, metrics="tracking", signal="x", ref="g", jobs=2, t_end=1)
    assert two.threads == 2 and one["status"] == ["ok"] * 4
    for name in one:
        assert list(one[name]) == list(two[name]), name
