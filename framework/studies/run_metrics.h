// The performance metrics of one finished run, by name: what `run --metrics` prints
// and writes to its JSON summary and what `sweep --metrics` writes per row, computed
// here only (the figures themselves: framework/studies/metrics.h).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/simulation/result.h"

namespace blocksim {

// One named figure of a metric set and its unit ("s", "%" or "" for the signal's).
struct MetricName {
  std::string name;
  std::string unit;
};

// Set "step": rise_time, settling_time, overshoot_percent, steady_state_error,
// peak_time, of `signal` against the final value of `reference`. Set "tracking":
// rmse, ise, iae, itae of reference - signal. Set "travel": extend_time, retract_time
// of an open-loop stroke of `signal` (metrics::travel_metrics; no reference read).
// InputError for another set.
const std::vector<MetricName>& metric_set(const std::string& set);
std::vector<std::string> metric_names(const std::string& set);

// The set's figures for one run, in metric_set() order; nullopt where one does not
// exist (never settled, never reached 90 %). InputError naming the set when a column
// is missing; std::invalid_argument for unusable samples (fewer than two rows).
std::vector<std::optional<double>> metric_values(const std::string& set, const SimulationResult& result,
                                                 const std::string& signal, const std::string& reference);

// The key a figure is written under (`run --json`, the embedding API, Python):
// its name, with "_s" for one in seconds (rise_time_s, overshoot_percent).
std::string metric_key(const MetricName& metric);

// metric_values() keyed by metric_key(), in metric_set() order.
std::vector<std::pair<std::string, std::optional<double>>> keyed_metric_values(
    const std::string& set, const SimulationResult& result, const std::string& signal, const std::string& reference);

// The logged column `name` of a result; InputError "no logged column 'NAME' for
// NEEDED_BY (columns: ...)" when there is none.
std::vector<double> logged_column(const SimulationResult& result, const std::string& name,
                                  const std::string& needed_by);

}  // namespace blocksim
