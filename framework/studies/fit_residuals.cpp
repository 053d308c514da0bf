#include "framework/studies/fit_residuals.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "framework/error.h"
#include "framework/io/parameter_file.h"
#include "framework/near_names.h"
#include "framework/studies/run_metrics.h"
#include "framework/text.h"

namespace blocksim {

namespace {

const std::vector<std::string>& target_sets() {
  static const std::vector<std::string> sets{"step", "tracking", "travel"};
  return sets;
}

bool is_initial_state(const std::string& name) { return name.rfind(kInitialStatePrefix, 0) == 0; }

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

void require_logged(const FitExperiment& x, const std::string& column, const std::string& why) {
  const auto& logged = x.diagram->log_columns();
  if (std::find(logged.begin(), logged.end(), column) == logged.end()) {
    std::vector<std::string> near = near_names(column, logged);
    throw InputError(x.label + ": " + why + " needs a logged column '" + column + "' in " + x.diagram->file() +
                     " (columns: " + join(logged) + ")" +
                     (near.empty() ? "" : "; did you mean " + quoted_list(near) + "?"));
  }
}

void check_names(const FitExperiment& x, const std::vector<std::string>& names) {
  std::vector<std::string> states;
  for (const auto& name : names) {
    if (!is_initial_state(name)) {
      if (std::string why = x.diagram->unknown_parameter_reason(name); !why.empty())
        throw InputError(x.label + ": " + x.diagram->file() + ": " + why);
      continue;
    }
    if (states.empty()) states = x.diagram->instantiate(x.overrides).model->state_names();
    std::string state = name.substr(kInitialStatePrefix.size());
    if (std::find(states.begin(), states.end(), state) == states.end()) {
      std::vector<std::string> near = near_names(state, states);
      throw InputError(x.label + ": " + x.diagram->file() + " has no state '" + state + "'" +
                       (near.empty() ? " (states: " + join(states) + ")" : " (did you mean " + quoted_list(near) + "?)"));
    }
  }
}

// The simulated span [t0, t_end] of the experiment, with its overrides.
std::pair<double, double> simulated_span(const FitExperiment& x) {
  SimulationOptions o = x.diagram->instantiate(x.overrides).simulation;
  x.simulation.apply(o);
  return {o.t0, o.t_end};
}

void check_data(const FitExperiment& x) {
  if (x.matches.empty()) return;
  if (!x.data) throw InputError(x.label + ": signals are matched but no data file is given");
  auto [t0, t_end] = simulated_span(x);
  const std::vector<double>& t = x.data->time();
  if (t.front() < t0 || t.back() > t_end)
    throw InputError(SourceLocation{x.data->file(), 0},
                     "data times [" + format_number(t.front()) + ", " + format_number(t.back()) +
                         "] s lie outside the simulated span [" + format_number(t0) + ", " + format_number(t_end) +
                         "] s of " + x.label + " (set t-end)");
  for (const auto& m : x.matches) {
    require_logged(x, m.signal, "matching data column '" + m.column + "'");
    x.data->column(m.column);
    if (!positive_finite(m.sigma))
      throw InputError(x.label + ": signal '" + m.signal + "': the noise level must be positive and finite");
  }
}

// The target's figure, with a time that does not exist counted as the record length.
std::optional<double> target_figure(const MetricTarget& target, const std::vector<std::pair<std::string, std::optional<double>>>& keyed,
                                    double record_length) {
  for (const auto& [key, value] : keyed)
    if (key == target.key) {
      if (value) return value;
      if (key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0) return record_length;
      return std::nullopt;
    }
  return std::nullopt;
}

}  // namespace

std::vector<std::string> metric_target_keys() {
  std::vector<std::string> keys;
  for (const auto& set : target_sets())
    for (const auto& m : metric_set(set)) keys.push_back(metric_key(m));
  return keys;
}

std::string metric_set_of_key(const std::string& key) {
  for (const auto& set : target_sets())
    for (const auto& m : metric_set(set))
      if (metric_key(m) == key) return set;
  std::vector<std::string> keys = metric_target_keys(), near = near_names(key, keys);
  throw InputError("unknown metric '" + key + "' (" + join(keys) + ")" +
                   (near.empty() ? "" : "; did you mean " + quoted_list(near) + "?"));
}

void check_fit_experiment(const FitExperiment& x, const std::vector<std::string>& names) {
  if (!positive_finite(x.weight)) throw InputError(x.label + ": the weight must be positive and finite");
  if (x.matches.empty() && x.targets.empty())
    throw InputError(x.label + ": nothing to fit to: give data (--data, --match) or metric targets (--target)");
  check_names(x, names);
  check_data(x);
  for (const auto& t : x.targets) {
    const std::string set = metric_set_of_key(t.key);
    require_logged(x, x.signal, "metric '" + t.key + "'");
    if (set != "travel") require_logged(x, x.reference, "metric '" + t.key + "'");
    if (!positive_finite(t.scale))
      throw InputError(x.label + ": metric '" + t.key + "': the scale must be positive and finite");
    if (!std::isfinite(t.value)) throw InputError(x.label + ": metric '" + t.key + "': the target must be finite");
  }
}

size_t residual_count(const FitExperiment& x) {
  size_t rows = x.data ? x.data->time().size() : 0;
  return rows * x.matches.size() + x.targets.size();
}

RunOutcome run_fit_experiment(const FitExperiment& x, const std::vector<std::string>& names,
                              const std::vector<double>& values) {
  Overrides overrides = x.overrides;
  SimulationOverrides simulation = x.simulation;
  for (size_t k = 0; k < names.size(); ++k) {
    if (is_initial_state(names[k]))
      simulation.initial_values.push_back({names[k].substr(kInitialStatePrefix.size()), values[k], {}});
    else
      overrides.emplace_back(names[k], format_number(values[k]));
  }
  return x.diagram->run(overrides, simulation);
}

std::vector<double> experiment_residuals(const FitExperiment& x, const SimulationResult& result) {
  std::vector<double> r;
  r.reserve(residual_count(x));
  const double root_w = std::sqrt(x.weight);
  const std::vector<double> t = logged_column(result, "time", x.label);
  for (const auto& m : x.matches) {
    const std::vector<double> model = interpolate_linear(t, logged_column(result, m.signal, x.label), x.data->time());
    const std::vector<double>& data = x.data->column(m.column);
    for (size_t i = 0; i < data.size(); ++i) r.push_back(root_w * (model[i] - data[i]) / m.sigma);
  }
  std::map<std::string, std::vector<std::pair<std::string, std::optional<double>>>> figures;
  for (const auto& target : x.targets) {
    const std::string set = metric_set_of_key(target.key);
    if (!figures.count(set)) figures[set] = keyed_metric_values(set, result, x.signal, x.reference);
    std::optional<double> figure = target_figure(target, figures[set], t.back() - t.front());
    if (!figure) throw std::invalid_argument("metric '" + target.key + "' does not exist for this run");
    r.push_back(root_w * (*figure - target.value) / target.scale);
  }
  return r;
}

ExperimentResiduals evaluate_fit_experiment(const FitExperiment& x, const std::vector<std::string>& names,
                                            const std::vector<double>& values, double failure_residual) {
  ExperimentResiduals out;
  try {
    RunOutcome run = run_fit_experiment(x, names, values);
    if (run.result.failure) {
      out.error = "solver failed at t = " + format_number(run.result.failure_time) + ": " + *run.result.failure;
    } else {
      out.values = experiment_residuals(x, run.result);
      out.ok = std::all_of(out.values.begin(), out.values.end(), [](double v) { return std::isfinite(v); });
      if (!out.ok) out.error = "a residual is not finite";
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  if (!out.ok) out.values.assign(residual_count(x), failure_residual);
  return out;
}

}  // namespace blocksim
