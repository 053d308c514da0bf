// Bounded nonlinear least squares, the second stage of a fit (fit.h): trust-region
// Levenberg-Marquardt with a dense QR step, Ceres' (libceres 2.1), in the module
// "ceres" (framework/studies/ceres/, framework/module.h), loaded when a fit runs so
// that the rest of blocksim never maps Ceres, glog and ATLAS.
//
// The problem is given as plain callbacks, so no Ceres type crosses the module's
// boundary; no exception may cross Ceres either: `evaluate` reports a failed point by
// returning false, and `stop_requested` ends the iterations between two steps.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace blocksim {

struct LeastSquaresProblem {
  int residuals = 0;
  int parameters = 0;
  std::vector<double> lower, upper;  // bounds on each parameter
  // The residuals at x into `r` and, when `jacobian` is not null, their Jacobian
  // (row-major, residuals x parameters); false: the point failed (Ceres then takes
  // it as a failed step).
  std::function<bool(const double* x, double* r, double* jacobian)> evaluate;
  std::function<bool()> stop_requested;
  int max_iterations = 0;  // FitOptions' values
  double function_tolerance = 0;
  double parameter_tolerance = 0;
};

struct LeastSquaresOutcome {
  int iterations = 0;
  std::string stop_reason;  // Ceres' termination type and message
};

// The module's table: minimises from x, leaving the estimate in x (parameters values).
struct LeastSquaresModule {
  LeastSquaresOutcome (*solve)(const LeastSquaresProblem& problem, double* x);
};

}  // namespace blocksim
