// Errors as Python exceptions: blocksim.InputError for bad input (the CLI's exit 2,
// its "FILE:LINE: error: ..." text as the message), blocksim.SolverError for a failed
// run (exit 3; e.result holds the rows computed before the failure, e.time the time),
// both subclasses of blocksim.Error. I/O failures are OSError.
#include <sstream>
#include <stdexcept>

#include "python/src/bindings.h"

namespace blocksim::python {
namespace {

// Created once, never released: the module's types live as long as the interpreter.
PyObject* error_type = nullptr;
PyObject* input_error_type = nullptr;
PyObject* solver_error_type = nullptr;

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  std::string qualified = std::string("blocksim.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const InputError& e) {
    PyErr_SetString(input_error_type, e.what());
  } catch (const ParamError& e) {
    PyErr_SetString(input_error_type, e.what());
  } catch (const std::invalid_argument& e) {  // a value the engine rejected: bad input, as for the CLI
    PyErr_SetString(input_error_type, e.what());
  } catch (const SolverError& e) {
    PyErr_SetString(solver_error_type, e.what());
  } catch (const IoError& e) {
    PyErr_SetString(PyExc_OSError, e.what());
  }
}

}  // namespace

void bind_errors(py::module_& m) {
  error_type = new_exception(m, "Error", PyExc_RuntimeError, "Base of blocksim's errors.");
  input_error_type = new_exception(m, "InputError", error_type,
                                   "Bad input: the diagram, a parameter, an option (blocksim's exit code 2). "
                                   "The message is the CLI's: 'FILE:LINE: error: ...'.");
  solver_error_type = new_exception(m, "SolverError", error_type,
                                    "The solver failed (exit code 3). e.result is the Result with the rows "
                                    "computed up to the failure, e.time the time it failed at.");
  py::register_exception_translator(translate);
}

void raise_solver_error(const embed::Failure& failure, py::object result) {
  // The CLI's words: "FILE: error: solver failed at t = T: WHY".
  std::ostringstream message;
  message << result.attr("file").cast<std::string>() << ": error: solver failed at t = " << failure.time << ": "
          << failure.message;
  py::object error = py::reinterpret_steal<py::object>(
      PyObject_CallFunction(solver_error_type, "s", message.str().c_str()));
  if (!error) throw py::error_already_set();
  error.attr("result") = result;
  error.attr("time") = failure.time;
  PyErr_SetObject(solver_error_type, error.ptr());
  throw py::error_already_set();
}

}  // namespace blocksim::python
