#include "framework/studies/objective.h"

#include <algorithm>
#include <cmath>

#include "framework/studies/batch.h"
#include "framework/io/parameter_file.h"
#include "framework/studies/metrics.h"
#include "framework/studies/run_metrics.h"

namespace blocksim {

ObjectiveKind parse_objective_kind(const std::string& text) {
  if (text == "ise") return ObjectiveKind::Ise;
  if (text == "iae") return ObjectiveKind::Iae;
  if (text == "itae") return ObjectiveKind::Itae;
  if (text == "rmse") return ObjectiveKind::Rmse;
  if (text == "step-spec") return ObjectiveKind::StepSpec;
  throw InputError("unknown objective '" + text + "' (ise, iae, itae, rmse, step-spec)");
}

const char* to_string(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::Ise: return "ise";
    case ObjectiveKind::Iae: return "iae";
    case ObjectiveKind::Itae: return "itae";
    case ObjectiveKind::Rmse: return "rmse";
    case ObjectiveKind::StepSpec: return "step-spec";
  }
  return "?";
}

std::vector<std::string> objective_columns(const ObjectiveSpec& spec) {
  if (spec.kind == ObjectiveKind::StepSpec) return {spec.signal, spec.reference};
  return {spec.error};
}

double objective_value(const ObjectiveSpec& spec, const SimulationResult& r) {
  std::string why = std::string("objective ") + to_string(spec.kind);
  std::vector<double> t = logged_column(r, "time", why);
  if (spec.kind == ObjectiveKind::StepSpec) {
    std::vector<double> x = logged_column(r, spec.signal, why), xr = logged_column(r, spec.reference, why);
    // From the reference's step (at t.front() for one stepped from the start, as the paper's).
    metrics::StepMetrics m = metrics::step_metrics(t, x, metrics::find_step(t, xr));
    const StepSpecLimits& l = spec.limits;
    double length = t.back() - t.front();
    double settling = m.settling_time ? *m.settling_time : 2 * length;
    auto excess = [](double value, double limit) { return std::max(0.0, value / limit - 1.0); };
    return excess(m.overshoot_percent, l.overshoot_percent) + excess(settling, l.settling_time) +
           excess(m.steady_state_error, l.steady_state_error) + (m.rise_time ? 0.0 : 1.0);
  }
  std::vector<double> e = logged_column(r, spec.error, why);
  switch (spec.kind) {
    case ObjectiveKind::Ise: return metrics::ise(t, e);
    case ObjectiveKind::Iae: return metrics::iae(t, e);
    case ObjectiveKind::Itae: return metrics::itae(t, e);
    default: return metrics::rmse(t, e);
  }
}

ExperimentObjective::ExperimentObjective(std::vector<Experiment> experiments, std::vector<std::string> names,
                                         Combine combine, int jobs)
    : experiments_(std::move(experiments)), names_(std::move(names)), combine_(combine), jobs_(jobs) {}

Score ExperimentObjective::evaluate(const std::vector<double>& values) const {
  std::vector<ExperimentScore> scores(experiments_.size());
  parallel_for(experiments_.size(), jobs_, [&](size_t i) { scores[i] = evaluate_experiment(i, values); });
  return combine(std::move(scores));
}

ExperimentScore ExperimentObjective::evaluate_experiment(size_t i, const std::vector<double>& values) const {
  const Experiment& x = experiments_[i];
  ExperimentScore out;
  try {
    Overrides overrides = x.overrides;
    for (size_t k = 0; k < names_.size(); ++k) overrides.emplace_back(names_[k], format_number(values[k]));
    RunOutcome run = x.diagram->run(overrides, x.simulation);
    if (run.result.failure) {
      out.error = "solver failed at t = " + format_number(run.result.failure_time) + ": " + *run.result.failure;
      return out;
    }
    out.value = objective_value(x.objective, run.result);
    out.ok = std::isfinite(out.value);
    if (!out.ok) out.error = "objective is not finite";
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

Score ExperimentObjective::combine(std::vector<ExperimentScore> scores) const {
  Score s;
  s.experiments = std::move(scores);
  s.feasible = std::all_of(s.experiments.begin(), s.experiments.end(), [](const auto& e) { return e.ok; });
  if (s.feasible)
    for (size_t i = 0; i < experiments_.size(); ++i) {
      double v = experiments_[i].weight * s.experiments[i].value;
      s.total = combine_ == Combine::Sum ? s.total + v : (i == 0 ? v : std::max(s.total, v));
    }
  return s;
}

}  // namespace blocksim
