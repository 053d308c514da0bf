// blocksim.Diagram: a diagram file (or string) with overrides and solver options, as
// embed::Simulation holds them; run, sweep and tune release the GIL while the engine
// works, so other Python threads (and Python blocks, which take it back per call) run.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>

#include "framework/expression.h"
#include "python/src/bindings.h"

namespace blocksim::python {

// A Python value as the expression text --set takes: numbers round-trip exactly.
std::string expression_text(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
    throw InputError("parameter values are numbers or expression strings, got " +
                     py::repr(value).cast<std::string>());
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value.cast<double>());
  return text;
}

namespace {

Overrides overrides_of(const py::object& set) {
  Overrides out;
  if (set.is_none()) return out;
  for (const auto& [name, value] : set.cast<py::dict>()) out.emplace_back(name.cast<std::string>(), expression_text(value));
  return out;
}

template <typename T>
void take(const py::dict& options, const char* name, std::optional<T>& into) {
  if (options.contains(name) && !options[name].is_none()) into = options[name].cast<T>();
}

template <typename E>
void take_choice(const py::dict& options, const char* name, std::optional<E>& into) {
  if (options.contains(name) && !options[name].is_none()) into = parse_choice<E>(options[name].cast<std::string>());
}

// run(t_end=..., rtol=..., ...): the options of `blocksim run` (--t-end, --rtol, ...).
void apply_options(const py::dict& options, SimulationOverrides& o) {
  static const char* known[] = {"t_end",   "rtol",          "atol",     "output_interval", "max_step",
                                "fixed_step", "solver",     "linear_solver", "jacobian", "output_times",
                                "zero_crossing", "max_consecutive_crossings"};
  for (const auto& [key, value] : options) {
    std::string name = key.cast<std::string>();
    if (std::find(std::begin(known), std::end(known), name) == std::end(known))
      throw InputError("unknown option '" + name + "' (options: t_end, rtol, atol, output_interval, max_step, "
                       "fixed_step, solver, linear_solver, jacobian, output_times, zero_crossing, "
                       "max_consecutive_crossings)");
  }
  take(options, "t_end", o.t_end);
  take(options, "rtol", o.rtol);
  take(options, "atol", o.atol);
  take(options, "output_interval", o.output_interval);
  take(options, "max_step", o.max_step);
  take(options, "fixed_step", o.fixed_step);
  take(options, "output_times", o.output_times);
  take(options, "max_consecutive_crossings", o.max_consecutive_crossings);
  take_choice(options, "solver", o.solver);
  take_choice(options, "linear_solver", o.linear_solver);
  take_choice(options, "jacobian", o.jacobian);
  if (options.contains("zero_crossing")) o.no_zero_crossing = !options["zero_crossing"].cast<bool>();
}

}  // namespace

embed::Simulation configured(const embed::Simulation& base, const py::object& set, const py::dict& options) {
  embed::Simulation sim = base;
  for (const auto& [name, value] : overrides_of(set)) sim.set(name, value);
  apply_options(options, sim.options());
  return sim;
}

namespace {

py::object run(const embed::Simulation& base, const py::object& set, bool check, const py::kwargs& options) {
  embed::Simulation sim = configured(base, set, options);
  std::shared_ptr<embed::Result> result;
  {
    py::gil_scoped_release unlocked;
    result = std::make_shared<embed::Result>(sim.run());
  }
  py::object r = py::cast(result);
  if (check && result->failure()) raise_solver_error(*result->failure(), r);
  return r;
}

py::dict parameters(const embed::Simulation& sim) {
  std::vector<ParameterRecord> table;
  {
    py::gil_scoped_release unlocked;
    table = sim.parameters();
  }
  py::dict out;
  for (const auto& p : table) out[py::str(p.scope.empty() ? p.name : p.scope + "/" + p.name)] = py::cast(p);
  return out;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<ParameterRecord>(m, "Parameter", "One <param> of the diagram or of a subsystem instance.")
      .def_readonly("name", &ParameterRecord::name)
      .def_readonly("scope", &ParameterRecord::scope, "'' for the diagram's, the instance path ('plant') else")
      .def_property_readonly("path", [](const ParameterRecord& p) { return p.scope.empty() ? p.name : p.scope + "/" + p.name; },
                             "what set= and the CLI's --set take: NAME or PATH/NAME")
      .def_readonly("value", &ParameterRecord::value)
      .def_readonly("text", &ParameterRecord::text, "the expression, after the overrides")
      .def_readonly("unit", &ParameterRecord::unit)
      .def_readonly("doc", &ParameterRecord::doc)
      .def("__repr__", [](const ParameterRecord& p) {
        return "Parameter(" + (p.scope.empty() ? p.name : p.scope + "/" + p.name) + " = " +
               py::repr(py::float_(p.value)).cast<std::string>() + (p.unit.empty() ? "" : " [" + p.unit + "]") +
               (p.doc.empty() ? "" : ": " + p.doc) + ")";
      });

  py::class_<embed::Simulation>(m, "Diagram", "A diagram with its overrides and solver options (blocksim.load).")
      .def_static("_from_file", &embed::Simulation::from_file, py::arg("path"))
      .def_static("_from_string", &embed::Simulation::from_string, py::arg("xml"), py::arg("name") = "diagram.xml")
      .def(
          "set",
          [](embed::Simulation& s, const std::string& name, const py::object& value) -> embed::Simulation& {
            return s.set(name, expression_text(value));
          },
          py::arg("name"), py::arg("value"), "an override for every later run (as --set NAME=VALUE)")
      .def_property_readonly("parameters", &parameters,
                             "every parameter by NAME or PATH/NAME: value, text, unit, doc, scope")
      .def("run", &run, py::arg("set") = py::none(), py::arg("check") = true,
           "Simulates once. set: {name: value} overrides for this run; keyword options as `blocksim run`'s "
           "(t_end, rtol, atol, solver, ...). A solver failure raises SolverError with e.result (the rows up "
           "to the failure); check=False returns that Result instead (r.failure says why).")
      .def("_sweep", &sweep)
      .def("_tune", &tune);
}

}  // namespace blocksim::python
