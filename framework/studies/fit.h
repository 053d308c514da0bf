// Parameter estimation: the weighted least-squares fit of diagram parameters (and
// initial states) to measured data and metric targets over several experiments
// (`blocksim fit`, docs/fitting.md). The residuals are framework/studies/fit_residuals.h's;
// the problem is
//
//     minimise  S(p) = sum_i r_i(p)^2   subject to  lo <= p <= hi
//
// solved in up to two stages:
// 1. optionally a derivative-free global search over the box (NLopt's DIRECT-L or
//    CRS2 through the tuner, framework/studies/tuner.h) on S, for residuals that are
//    not smooth (metric targets, stick-slip) or a start far from the optimum;
//    then, optionally, the tuner's BOBYQA from the best point (local_evals runs): a
//    derivative-free polish where difference quotients of the residuals are noise;
// 2. Levenberg-Marquardt with bounds (Ceres Solver's trust-region minimiser, dense
//    QR) from the best point found, with the Jacobian from central differences over
//    whole simulations,
//        dr/dp_j = (r(p + h_j e_j) - r(p - h_j e_j)) / (2 h_j),
//        h_j = step_fraction * max(|p_j|, 0.01 (hi_j - lo_j))
//    (one-sided at a bound), the 2n runs of one Jacobian on `jobs` threads, each run
//    its own model instance (framework/studies/batch.h), so the numbers do not depend
//    on the number of threads.
// The result carries the uncertainty of the estimate from the Jacobian at the optimum
// (framework/studies/fit_uncertainty.h). Every point is run once: a point asked for
// again (Ceres evaluates an accepted step's residuals and then its Jacobian) is
// answered from the record of points run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "framework/studies/fit_residuals.h"
#include "framework/studies/fit_uncertainty.h"
#include "framework/studies/tuner.h"

namespace blocksim {

struct FitProgress {
  int evaluation = 0;  // 1-based count of points run
  int budget = 0;      // a nominal total, for a progress bar
  std::string stage;   // "start", "global direct", "levenberg-marquardt", "jacobian"
  std::vector<double> x;
  double cost = 0;     // S at x
  bool ok = false;     // every experiment ran at x
  std::string error;   // the first failure at x
  std::vector<double> best_x;
  double best_cost = 0;
};

struct FitOptions {
  std::string global;      // "" (none) | direct | crs2
  int global_evals = 0;    // 0: 30 per parameter
  int local_evals = 0;     // BOBYQA runs after the global stage (or from the start); 0: none
  int max_iterations = 30;  // of Levenberg-Marquardt
  double step_fraction = 1e-3;
  double failure_residual = 1e3;  // every residual of a failed run
  double function_tolerance = 1e-8, parameter_tolerance = 1e-8;
  unsigned long seed = 1;  // CRS2 is randomised
  int jobs = 0;            // threads; 0: one per core
  IdentifiabilityThresholds identifiability;
  std::function<void(const FitProgress&)> progress;  // after every point run
};

struct FitResult {
  std::vector<double> start, estimate;
  double start_cost = 0, cost = 0;  // S(start), S(estimate)
  bool start_ok = false, ok = false;  // every experiment ran there
  std::vector<bool> at_bound;       // the estimate sits on LO or HI
  int evaluations = 0, failed_evaluations = 0, iterations = 0;
  std::string global_stop;          // the global stage's stop reason ("" when none ran)
  std::string stop_reason;          // Levenberg-Marquardt's, in Ceres' words
  std::vector<ExperimentResiduals> experiments;  // at the estimate
  FitUncertainty uncertainty;       // at the estimate (not computed, every error infinite, when interrupted)
  // The signal of an interrupt request (framework/interrupt.h) that ended the fit at
  // the next evaluation: the estimate is then the best point evaluated so far.
  int interrupted = 0;
};

// Throws InputError for no parameters, empty or inverted bounds, a start outside
// them, no experiments, or an experiment check_fit_experiment rejects; never for a
// failing run. Interrupted when a stop is requested before the start is evaluated.
FitResult fit(const std::vector<FitExperiment>& experiments, const std::vector<TunedParameter>& parameters,
              const FitOptions& options);

}  // namespace blocksim
