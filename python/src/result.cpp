// blocksim.Result. The columns are NumPy views into the C++ result's row-major
// values (a stride of one row, no copy), read-only, each keeping the Result alive
// through its base object, so a view stays valid after the Result goes out of scope.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "framework/io/output_files.h"
#include "python/src/bindings.h"

namespace blocksim::python {
namespace {

using ResultPtr = std::shared_ptr<embed::Result>;

py::array read_only(py::array a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

size_t column_index(const embed::Result& r, const std::string& name) {
  const auto& names = r.column_names();
  for (size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return c;
  try {
    r.column(name);  // the message naming the columns there are
  } catch (const InputError& e) {
    throw py::key_error(e.message());
  }
  throw py::key_error(name);
}

py::array column_view(const ResultPtr& self, const std::string& name) {
  const SimulationResult& r = self->outcome().result;
  const size_t c = column_index(*self, name);
  const auto stride = static_cast<py::ssize_t>(r.columns.size() * sizeof(double));
  if (r.rows() == 0) return read_only(py::array_t<double>(0));
  return read_only(py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(r.rows())}, {stride},
                             r.values.data() + c, py::cast(self)));
}

py::array values_view(const ResultPtr& self) {
  const SimulationResult& r = self->outcome().result;
  const auto cols = static_cast<py::ssize_t>(r.columns.size());
  if (r.rows() == 0) return read_only(py::array_t<double>(std::vector<py::ssize_t>{0, cols}));
  return read_only(py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(r.rows()), cols},
                             {cols * static_cast<py::ssize_t>(sizeof(double)), py::ssize_t{sizeof(double)}},
                             r.values.data(), py::cast(self)));
}

py::dict units_of(const embed::Result& r) {
  py::dict units;
  for (const auto& name : r.column_names()) units[py::str(name)] = r.unit(name);
  return units;
}

py::list events_of(const embed::Result& r) {
  py::list events;
  for (const auto& e : r.events()) {
    py::dict event;
    event["time"] = e.time;
    event["block"] = e.block;
    event["surface"] = e.surface;
    event["direction"] = e.direction > 0 ? "rising" : "falling";  // as `run --events` writes
    events.append(event);
  }
  return events;
}

py::dict parameters_of(const embed::Result& r) {
  py::dict values;
  for (const auto& p : r.outcome().parameters) values[py::str(p.name)] = p.value;
  return values;
}

}  // namespace

void bind_result(py::module_& m) {
  py::class_<embed::Failure>(m, "Failure", "Where and why a run failed.")
      .def_readonly("time", &embed::Failure::time, "time of the failure [s]")
      .def_readonly("message", &embed::Failure::message)
      .def("__repr__", [](const embed::Failure& f) {
        return "Failure(time=" + py::repr(py::float_(f.time)).cast<std::string>() + ", message=" +
               py::repr(py::str(f.message)).cast<std::string>() + ")";
      });

  py::class_<embed::Result, ResultPtr>(m, "Result",
                                       "The rows, statistics, events and failure of one run (blocksim run's "
                                       "CSV and --json). Columns are read-only NumPy views, no copies.")
      .def_property_readonly("time", [](const ResultPtr& r) { return column_view(r, "time"); })
      .def("__getitem__", &column_view, py::arg("column"))
      .def("__contains__", [](const embed::Result& r, const std::string& name) {
        const auto& n = r.column_names();
        return std::find(n.begin(), n.end(), name) != n.end();
      })
      .def("__len__", &embed::Result::rows)
      .def_property_readonly("columns", &embed::Result::column_names, "'time', then the logged columns")
      .def_property_readonly("values", &values_view, "rows x columns, as the CSV (a view)")
      .def_property_readonly("units", &units_of)
      .def_property_readonly("stats", &embed::Result::statistics,
                             "solver and event statistics (run --json's): steps, rhs_evals, solve_s, ...")
      .def_property_readonly("events", &events_of, "located zero crossings: time, block, surface, direction")
      .def_property_readonly("warnings", &embed::Result::warnings)
      .def_property_readonly("failure", &embed::Result::failure, "None, or where and why the solver failed")
      .def_property_readonly("parameters", &parameters_of, "the diagram's parameters as evaluated for this run")
      .def_property_readonly("file", [](const embed::Result& r) { return r.outcome().file; })
      .def_property_readonly("diagram", [](const embed::Result& r) { return r.outcome().diagram_name; })
      .def(
          "metrics",
          [](const embed::Result& r, const std::string& kind, const std::string& signal, const std::string& ref) {
            return r.metrics(kind, signal, ref);
          },
          py::arg("kind") = "step", py::arg("signal") = "", py::arg("ref") = "",
          "run --metrics: 'step' (rise, settling, peak time, overshoot, steady-state error of signal towards "
          "ref's final value, times from ref's step) or 'tracking' (rmse, ise, iae, itae of ref - signal); None "
          "where undefined; signal and ref found by name when not given (x and x_ref, ref and the one other column)")
      .def(
          "to_csv",
          [](const embed::Result& r, const std::string& path) {
            py::gil_scoped_release unlocked;
            write_csv(path, r.outcome().result);
          },
          py::arg("path"), "the CSV `blocksim run --out` writes, byte for byte")
      .def("__repr__", [](const embed::Result& r) {
        return "<blocksim.Result " + r.outcome().diagram_name + ": " + std::to_string(r.rows()) + " rows x " +
               std::to_string(r.column_names().size()) + " columns" + (r.failure() ? ", failed>" : ">");
      });
}

}  // namespace blocksim::python
