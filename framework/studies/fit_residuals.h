// The residuals of one fit experiment: what `blocksim fit` minimises the squares of.
//
// An experiment is a diagram with its own overrides and simulation settings, the
// estimated parameters on top (diagram or subsystem parameters by name, initial
// states as "initial:BLOCK.STATE"), and what its run is compared with:
// - measured data: for each matched signal and every data row,
//       r = sqrt(w) * (y_model(t_i) - y_data(t_i)) / sigma
//   with y_model linearly interpolated from the logged output onto the data's times
//   (framework/studies/measured_data.h) and sigma the signal's noise level (1 / its
//   weight);
// - metric targets: for each figure (metric_key() of the step, tracking or travel
//   sets, framework/studies/run_metrics.h),
//       r = sqrt(w) * (m - target) / scale.
//   A time that does not exist (never settled, never reached 90 %, never came back)
//   counts as the record's length, so the residual still says "too slow" and grows
//   towards it; another missing figure counts as a failed run.
// w is the experiment's weight. A run that fails (solver failure, a value a block
// rejects) gives every residual of its experiment the failure value: large and
// finite, so a least-squares method rejects the step instead of crashing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/studies/diagram_template.h"
#include "framework/studies/measured_data.h"

namespace blocksim {

struct SignalMatch {
  std::string signal;  // logged column of the diagram
  std::string column;  // column of the data file
  double sigma = 1.0;  // noise level, in the signal's unit (> 0)
};

struct MetricTarget {
  std::string key;     // "rise_time_s", "overshoot_percent", "extend_time_s", ...
  double value = 0;
  double scale = 1.0;  // what one unit of residual is worth (> 0)
};

struct FitExperiment {
  std::string label;
  std::shared_ptr<const DiagramTemplate> diagram;
  Overrides overrides;
  SimulationOverrides simulation;
  std::shared_ptr<const MeasuredData> data;  // null: no data
  std::vector<SignalMatch> matches;
  std::vector<MetricTarget> targets;
  std::string signal = "x", reference = "x_ref";  // what the metrics are of
  double weight = 1.0;
};

// The metric set ("step", "tracking", "travel") a target key belongs to; InputError
// listing every key otherwise.
std::string metric_set_of_key(const std::string& key);
std::vector<std::string> metric_target_keys();

// The prefix of an estimated initial state: "initial:plant/piston.x".
inline const std::string kInitialStatePrefix = "initial:";

// InputError unless the experiment can be evaluated: every name of `names` is a
// parameter of its diagram or one of its states, every matched signal and metric
// column is logged, every matched column is in the data, every data time lies in
// the simulated span, and sigmas, scales and the weight are positive and finite.
void check_fit_experiment(const FitExperiment& experiment, const std::vector<std::string>& names);

// How many residuals the experiment gives: rows times matches, plus the targets.
size_t residual_count(const FitExperiment& experiment);

// One run of the experiment with the estimated parameters `names` at `values`.
RunOutcome run_fit_experiment(const FitExperiment& experiment, const std::vector<std::string>& names,
                              const std::vector<double>& values);

// The residuals of a finished run, in the order: each match's rows, then the targets.
std::vector<double> experiment_residuals(const FitExperiment& experiment, const SimulationResult& result);

// The residuals of the experiment at `values`; on failure, every one is
// `failure_residual` and `error` says why.
struct ExperimentResiduals {
  std::vector<double> values;
  bool ok = false;
  std::string error;
};
ExperimentResiduals evaluate_fit_experiment(const FitExperiment& experiment, const std::vector<std::string>& names,
                                            const std::vector<double>& values, double failure_residual);

}  // namespace blocksim
