"""Errors are exceptions with the CLI's messages; a failed run keeps its rows."""

import numpy as np
import pytest

import blocksim

BLOWUP = """<?xml version="1.0"?>
<diagram name="blowup" version="1">
  <block type="Clock" name="t"/>
  <block type="Fcn" name="f" expr="1/(1-u)"/>
  <block type="Integrator" name="x"/>
  <connect from="t" to="f"/>
  <connect from="f" to="x"/>
  <log signal="x" as="x"/>
  <simulation t_end="2" output_interval="0.01" solver="rk4" fixed_step="0.01"/>
</diagram>
"""


def stderr_first_line(ran):
    return ran.stderr.splitlines()[0]


def test_hierarchy():
    assert issubclass(blocksim.InputError, blocksim.Error)
    assert issubclass(blocksim.SolverError, blocksim.Error)
    assert not issubclass(blocksim.InputError, blocksim.SolverError)


def test_missing_file_is_input_error_naming_it():
    # (The CLI's own option check refuses a missing file before blocksim reads it.)
    with pytest.raises(blocksim.InputError, match="cannot open 'diagrams/nope.xml': no such file"):
        blocksim.load("diagrams/nope.xml")


def test_bad_xml_names_file_and_line(cli, tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text('<?xml version="1.0"?>\n<diagram name="d" version="1">\n  <block type="Gain" name="g" K="1+"/>\n'
                   '  <log signal="g" as="y"/>\n</diagram>\n')
    ran = cli("run", bad, "--out", tmp_path / "o.csv")
    assert ran.returncode == 2
    with pytest.raises(blocksim.InputError) as e:
        blocksim.load(str(bad))
    assert str(e.value) == stderr_first_line(ran)
    assert str(e.value).startswith(str(bad) + ":3: error: ")
    assert not (tmp_path / "o.csv").exists()


def test_unknown_parameter_is_input_error_with_suggestion():
    d = blocksim.load("diagrams/closed_loop_cascade.xml")
    with pytest.raises(blocksim.InputError, match="MLL.*did you mean 'ML'"):
        d.run(set={"MLL": 5})


def test_bad_options_are_input_errors():
    d = blocksim.load("diagrams/closed_loop_cascade.xml")
    with pytest.raises(blocksim.InputError, match="unknown solver 'cvode'"):
        d.run(solver="cvode")
    with pytest.raises(blocksim.InputError, match="unknown option 't_ned'"):
        d.run(t_ned=1)
    with pytest.raises(blocksim.InputError, match="numbers or expression strings"):
        d.run(set={"ML": [1, 2]})


def test_failed_run_raises_solver_error_with_the_rows_up_to_the_failure(cli, tmp_path):
    path = tmp_path / "blowup.xml"
    path.write_text(BLOWUP)
    ran = cli("run", path, "--out", tmp_path / "cli.csv", "--quiet")
    assert ran.returncode == 3
    with pytest.raises(blocksim.SolverError) as e:
        blocksim.load(str(path)).run()
    assert str(e.value) == stderr_first_line(ran)
    r = e.value.result
    assert e.value.time == 1.0 and r.failure.time == 1.0 and "non-finite" in r.failure.message
    r.to_csv(str(tmp_path / "py.csv"))
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    # x = -ln(1 - t) up to the failure (rk4, h = 0.01: close, not exact).
    t = r.time
    assert len(t) == 100 and t[-1] < 1.0
    np.testing.assert_allclose(r["x"][t < 0.9], -np.log(1 - t[t < 0.9]), rtol=1e-6)


def test_check_false_returns_the_failed_result(tmp_path):
    path = tmp_path / "blowup.xml"
    path.write_text(BLOWUP)
    r = blocksim.load(str(path)).run(check=False)
    assert r.failure is not None and len(r) == 100


def test_string_diagrams_cannot_sweep():
    d = blocksim.loads(BLOWUP, "blowup.xml")
    with pytest.raises(blocksim.InputError, match="needs a diagram file"):
        d.sweep(grid={})
