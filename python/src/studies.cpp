// Diagram._sweep and Diagram._tune: Python values into the embedding API's study
// requests, the answers back as NumPy columns and dicts. blocksim/__init__.py wraps
// them with keyword arguments (and pandas, when asked).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "framework/expression.h"
#include "framework/studies/run_metrics.h"
#include "python/src/bindings.h"

namespace blocksim::python {

namespace {

template <typename T>
T get(const py::dict& d, const char* key, T fallback) {
  return d.contains(key) && !d[key].is_none() ? d[key].cast<T>() : fallback;
}

SweepSpec sweep_spec(const py::dict& study) {
  SweepSpec spec;
  for (const auto& [name, values] : get<py::dict>(study, "grid", py::dict())) {
    GridAxis axis{name.cast<std::string>(), {}};
    for (const auto& v : values.cast<py::sequence>()) axis.values.push_back(expression_text(v));
    spec.grid.push_back(std::move(axis));
  }
  for (const auto& [name, dist] : get<py::dict>(study, "distributions", py::dict())) {
    auto d = dist.cast<py::tuple>();
    std::string kind = d.size() == 3 ? d[0].cast<std::string>() : "";
    if (kind != "normal" && kind != "uniform")
      throw InputError("distribution of " + name.cast<std::string>() +
                       ": give ('normal', mean, sigma) or ('uniform', low, high), got " + py::repr(dist).cast<std::string>());
    spec.distributions.push_back({name.cast<std::string>(),
                                  kind == "normal" ? Distribution::Kind::Normal : Distribution::Kind::Uniform,
                                  d[1].cast<double>(), d[2].cast<double>()});
  }
  spec.monte_carlo = get<int>(study, "monte_carlo", 0);
  spec.seed = get<std::uint64_t>(study, "seed", 1);
  spec.metrics = get<std::string>(study, "metrics", "");
  spec.signal = get<std::string>(study, "signal", "x");
  spec.reference = get<std::string>(study, "ref", "x_ref");
  spec.jobs = get<int>(study, "jobs", 0);
  if (spec.monte_carlo < 0 || spec.jobs < 0) throw InputError("sweep: monte_carlo and jobs must not be negative");
  return spec;
}

// The table as columns: run and the statistics as integers, the swept values and
// metrics as floats (NaN where a metric is undefined or the run failed), status and
// error as lists of str. The rows are the CSV's.
py::dict sweep_columns(const embed::SweepTable& t) {
  const size_t n = t.rows.size();
  const std::vector<std::string> swept = swept_names(t.spec);
  const std::vector<std::string> metrics = t.spec.metrics.empty() ? std::vector<std::string>{} : metric_names(t.spec.metrics);
  // One new array each (a vector filled with copies of one handle would share it).
  auto arrays = [n](size_t count, auto element) {
    std::vector<py::array_t<decltype(element)>> out;
    for (size_t k = 0; k < count; ++k) out.emplace_back(static_cast<py::ssize_t>(n));
    return out;
  };
  py::array_t<long long> run(static_cast<py::ssize_t>(n));
  std::vector<py::array_t<double>> values = arrays(swept.size(), 0.0);
  std::vector<py::array_t<double>> figures = arrays(metrics.size(), 0.0);
  const auto& stat_names = solver_statistic_names();
  std::vector<py::array_t<long long>> stats = arrays(stat_names.size(), 0LL);
  py::list status, error;
  const auto constant = [](const std::string&) -> std::optional<double> { return std::nullopt; };
  for (size_t i = 0; i < n; ++i) {
    const SweepRow& r = t.rows[i];
    run.mutable_at(i) = static_cast<long long>(r.run.index);
    for (size_t k = 0; k < swept.size(); ++k) values[k].mutable_at(i) = evaluate_expression(r.run.values[k].second, constant);
    status.append(r.status);
    error.append(r.message);
    for (size_t k = 0; k < metrics.size(); ++k)
      figures[k].mutable_at(i) = k < r.metrics.size() && r.metrics[k] ? *r.metrics[k] : std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> s = solver_statistic_values(r.stats);
    for (size_t k = 0; k < stats.size(); ++k) stats[k].mutable_at(i) = static_cast<long long>(s[k]);
  }
  py::dict columns;  // in sweep_columns() order
  columns["run"] = run;
  for (size_t k = 0; k < swept.size(); ++k) columns[py::str(swept[k])] = values[k];
  columns["status"] = status;
  columns["error"] = error;
  for (size_t k = 0; k < metrics.size(); ++k) columns[py::str(metrics[k])] = figures[k];
  for (size_t k = 0; k < stats.size(); ++k) columns[stat_names[k]] = stats[k];
  return columns;
}

embed::TuneRequest tune_request(const py::dict& study) {
  embed::TuneRequest q;
  for (const auto& [name, bounds] : get<py::dict>(study, "vary", py::dict())) {
    auto b = bounds.cast<py::sequence>();
    if (b.size() != 2 && b.size() != 3)
      throw InputError("vary " + name.cast<std::string>() + ": give (low, high) or (low, high, start), got " +
                       py::repr(bounds).cast<std::string>());
    embed::TuneRequest::Vary v{name.cast<std::string>(), b[0].cast<double>(), b[1].cast<double>(), std::nullopt};
    if (b.size() == 3) v.start = b[2].cast<double>();
    q.vary.push_back(v);
  }
  q.objective = get<std::string>(study, "objective", "itae");
  q.columns.error = get<std::string>(study, "error", "e");
  q.columns.signal = get<std::string>(study, "signal", "x");
  q.columns.reference = get<std::string>(study, "ref", "x_ref");
  q.columns.limits = {get<double>(study, "max_overshoot", 10), get<double>(study, "max_settling", 2),
                      get<double>(study, "max_ess", 1e-3)};
  static const char* reserved[] = {"diagram", "objective", "error", "weight", "t_end"};
  for (const auto& given : get<py::list>(study, "experiments", py::list())) {
    embed::TuneExperiment x;
    for (const auto& [key, value] : given.cast<py::dict>()) {
      std::string k = key.cast<std::string>();
      if (std::find(std::begin(reserved), std::end(reserved), k) == std::end(reserved))
        x.overrides.emplace_back(k, expression_text(value));
    }
    const py::dict d = given.cast<py::dict>();
    if (d.contains("diagram")) x.diagram = py::str(d["diagram"]).cast<std::string>();
    if (d.contains("objective")) x.objective = d["objective"].cast<std::string>();
    if (d.contains("error")) x.error = d["error"].cast<std::string>();
    if (d.contains("weight")) x.weight = d["weight"].cast<double>();
    if (d.contains("t_end")) x.t_end = d["t_end"].cast<double>();
    q.experiments.push_back(std::move(x));
  }
  std::string combine = get<std::string>(study, "combine", "sum");
  if (combine != "sum" && combine != "max") throw InputError("combine must be 'sum' or 'max', got '" + combine + "'");
  q.combine = combine == "sum" ? Combine::Sum : Combine::Max;
  q.tuner.local = get<std::string>(study, "local", "bobyqa");
  q.tuner.global = get<std::string>(study, "global_method", "");
  q.tuner.max_evals = get<int>(study, "max_evals", 150);
  q.tuner.global_evals = get<int>(study, "global_evals", 0);
  q.tuner.xtol = get<double>(study, "xtol", 1e-4);
  q.tuner.seed = get<unsigned long>(study, "seed", 1);
  q.jobs = get<int>(study, "jobs", 0);
  return q;
}

py::dict point(const std::vector<std::string>& names, const std::vector<double>& x) {
  py::dict d;
  for (size_t i = 0; i < names.size() && i < x.size(); ++i) d[py::str(names[i])] = x[i];
  return d;
}

py::object value_or_none(const ExperimentScore& s) { return s.ok ? py::object(py::float_(s.value)) : py::none(); }

py::dict tune_answer(const embed::TuneOutcome& o) {
  const TuneResult& r = o.result;
  py::dict a;
  a["best"] = point(o.names, r.best);
  a["value"] = r.best_value;
  a["feasible"] = r.feasible;
  a["start"] = point(o.names, r.start);
  a["start_value"] = r.start_feasible ? py::object(py::float_(r.start_value)) : py::none();
  a["evaluations"] = r.evaluations;
  a["infeasible"] = r.infeasible;
  a["stop"] = r.stop_reason;
  py::list experiments;
  for (size_t i = 0; i < o.labels.size(); ++i) {
    py::dict x;
    x["label"] = o.labels[i];
    x["start"] = i < o.start.experiments.size() ? value_or_none(o.start.experiments[i]) : py::none();
    x["best"] = i < o.best.experiments.size() ? value_or_none(o.best.experiments[i]) : py::none();
    x["error"] = i < o.start.experiments.size() ? o.start.experiments[i].error : "";
    experiments.append(x);
  }
  a["experiments"] = experiments;
  return a;
}

}  // namespace

py::tuple sweep(const embed::Simulation& base, const py::object& set, const py::dict& study, const py::dict& options) {
  embed::Simulation sim = configured(base, set, options);
  SweepSpec spec = sweep_spec(study);
  embed::SweepTable table;
  {
    py::gil_scoped_release unlocked;
    table = sim.sweep(std::move(spec));
  }
  return py::make_tuple(sweep_columns(table), table.threads, table.wall_seconds);
}

py::dict tune(const embed::Simulation& base, const py::object& set, const py::dict& study, const py::dict& options) {
  embed::Simulation sim = configured(base, set, options);
  embed::TuneRequest request = tune_request(study);
  embed::TuneOutcome outcome;
  {
    py::gil_scoped_release unlocked;
    outcome = sim.tune(request);
  }
  return tune_answer(outcome);
}

}  // namespace blocksim::python
