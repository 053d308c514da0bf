// The parts of the blocksim Python module (_core), one file each; module.cpp calls
// them in this order. Everything here binds framework/embed/blocksim.h: the module
// adds no simulation logic of its own.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "framework/embed/blocksim.h"

namespace blocksim::python {

namespace py = pybind11;

// blocksim.Error, .InputError, .SolverError and the translation of the C++ errors.
void bind_errors(py::module_& m);
// Raises blocksim.SolverError for a failed run, with the Result as e.result.
[[noreturn]] void raise_solver_error(const embed::Failure& failure, py::object result);
// blocksim.Result: NumPy views of the columns, statistics, events, metrics, CSV.
void bind_result(py::module_& m);
// blocksim.Simulation (what blocksim.load returns): parameters, run, sweep, tune.
void bind_simulation(py::module_& m);
// A Python number or expression string as the text --set takes (numbers exactly).
std::string expression_text(const py::handle& value);
// `base` with the run's overrides (a dict or None) and `blocksim run` options
// (t_end, rtol, solver, ...; InputError naming the known ones for another).
embed::Simulation configured(const embed::Simulation& base, const py::object& set, const py::dict& options);
// Diagram._sweep and ._tune (studies.cpp).
py::tuple sweep(const embed::Simulation& base, const py::object& set, const py::dict& study, const py::dict& options);
py::dict tune(const embed::Simulation& base, const py::object& set, const py::dict& study, const py::dict& options);
// _register_block: Python classes as block types of the registry.
void bind_python_blocks(py::module_& m);

}  // namespace blocksim::python
