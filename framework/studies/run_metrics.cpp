#include "framework/studies/run_metrics.h"

#include <stdexcept>

#include "framework/error.h"
#include "framework/studies/metrics.h"
#include "framework/text.h"

namespace blocksim {

const std::vector<MetricName>& metric_set(const std::string& set) {
  static const std::vector<MetricName> step{{"rise_time", "s"},
                                            {"settling_time", "s"},
                                            {"overshoot_percent", "%"},
                                            {"steady_state_error", ""},
                                            {"peak_time", "s"}};
  static const std::vector<MetricName> tracking{{"rmse", ""}, {"ise", ""}, {"iae", ""}, {"itae", ""}};
  static const std::vector<MetricName> travel{{"extend_time", "s"}, {"retract_time", "s"}};
  if (set == "step") return step;
  if (set == "tracking") return tracking;
  if (set == "travel") return travel;
  throw InputError("unknown metric set '" + set + "' (step, tracking, travel)");
}

std::vector<std::string> metric_names(const std::string& set) {
  std::vector<std::string> names;
  for (const auto& m : metric_set(set)) names.push_back(m.name);
  return names;
}

std::vector<double> logged_column(const SimulationResult& result, const std::string& name,
                                  const std::string& needed_by) {
  try {
    return result.column(name);
  } catch (const std::out_of_range&) {
    throw InputError("no logged column '" + name + "' for " + needed_by + " (columns: " + join(result.columns) + ")");
  }
}

std::vector<std::optional<double>> metric_values(const std::string& set, const SimulationResult& result,
                                                 const std::string& signal, const std::string& reference) {
  metric_set(set);  // an unknown set is an error before any column is looked at
  const std::string needed_by = "the " + set + " metrics";
  const std::vector<double> t = logged_column(result, "time", needed_by);
  const std::vector<double> x = logged_column(result, signal, needed_by);
  if (set == "travel") {
    const metrics::TravelMetrics m = metrics::travel_metrics(t, x);
    return {m.extend_time, m.retract_time};
  }
  const std::vector<double> xr = logged_column(result, reference, needed_by);
  if (set == "step") {
    const metrics::StepMetrics m = metrics::step_metrics(t, x, xr.back(), x.front());
    return {m.rise_time, m.settling_time, m.overshoot_percent, m.steady_state_error, m.peak_time};
  }
  std::vector<double> e(t.size());
  for (size_t i = 0; i < t.size(); ++i) e[i] = xr[i] - x[i];
  return {metrics::rmse(t, e), metrics::ise(t, e), metrics::iae(t, e), metrics::itae(t, e)};
}

std::string metric_key(const MetricName& metric) { return metric.name + (metric.unit == "s" ? "_s" : ""); }

std::vector<std::pair<std::string, std::optional<double>>> keyed_metric_values(
    const std::string& set, const SimulationResult& result, const std::string& signal, const std::string& reference) {
  const auto values = metric_values(set, result, signal, reference);
  const auto& names = metric_set(set);
  std::vector<std::pair<std::string, std::optional<double>>> keyed;
  for (size_t i = 0; i < names.size(); ++i) keyed.emplace_back(metric_key(names[i]), values[i]);
  return keyed;
}

}  // namespace blocksim
