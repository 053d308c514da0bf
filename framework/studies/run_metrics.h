// The performance metrics of one finished run, by name: what `run --metrics` prints
// and writes to its JSON summary and what `sweep --metrics` writes per row, computed
// here only (the figures themselves: framework/studies/metrics.h).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/simulation/result.h"
#include "framework/studies/metric_accumulators.h"
#include "framework/studies/metrics.h"

namespace blocksim {

// One named figure of a metric set and its unit ("s", "%" or "" for the signal's).
struct MetricName {
  std::string name;
  std::string unit;
};

// Set "step": rise_time, settling_time, overshoot_percent, steady_state_error,
// peak_time, of `signal` against the final value of `reference`, every time from the
// step. Set "tracking": rmse (over the whole run), ise, iae, itae (from the step, ITAE
// weighted by the time since it) of reference - signal. Set "travel": extend_time,
// retract_time of an open-loop stroke of `signal` (metrics::travel_metrics; no
// reference read). InputError for another set.
const std::vector<MetricName>& metric_set(const std::string& set);
std::vector<std::string> metric_names(const std::string& set);

// What a metric set compares. A column name left empty is found among the logged
// columns (resolve_metric_columns); `ref_value` is a constant reference instead of a
// column; `step_time` the step's instant, else found in the reference column (its
// first sample that departs from its initial value; metrics::find_step) or, against
// a constant, the first sample.
struct MetricRequest {
  std::string set;  // "step" or "tracking"
  std::string signal, reference;
  std::optional<double> ref_value;
  std::optional<double> step_time;  // [s]
};

// The request with its empty names filled in from `columns` (the logged names, with
// or without "time"), by this rule:
// - reference: the one column that reads as a reference: named ref, reference or
//   setpoint, or NAME_ref, ref_NAME, NAME_reference, NAME_setpoint (case aside);
// - signal: NAME for a reference NAME_ref or ref_NAME when NAME is logged (x for
//   x_ref), else the one column left once time and the references are set aside.
// InputError listing the candidates when none or several fit, and for both a
// reference column and a constant reference value.
MetricRequest resolve_metric_columns(const MetricRequest& request, const std::vector<std::string>& columns);

// The figures of one run and what they were measured against.
struct MetricReport {
  MetricRequest request;  // resolved: the names used
  metrics::Step step;     // the step the figures are measured from (time: as found or given)
  bool step_found = false;  // true when the step time was found in the reference column
  std::vector<std::pair<std::string, std::optional<double>>> values;  // keyed by metric_key, metric_set() order
};

// The request's figures for one run (names resolved by resolve_metric_columns);
// InputError naming the set when a column is missing or the step time is outside
// the record; std::invalid_argument for unusable samples.
MetricReport measure_metrics(const MetricRequest& request, const SimulationResult& result);

// The figures of the step and tracking sets in metric_set() order, from what the
// accumulators give (measure_metrics and MetricSink assemble them here).
std::vector<std::optional<double>> step_set_values(const metrics::StepMetrics& m);
std::vector<std::optional<double>> tracking_set_values(const metrics::TrackingAccumulator::Figures& f);
// `values` (metric_set(report.request.set) order) into report.values, keyed by metric_key.
void set_values(MetricReport& report, const std::vector<std::optional<double>>& values);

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
