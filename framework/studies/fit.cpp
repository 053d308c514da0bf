#include "framework/studies/fit.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <limits>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/module.h"
#include "framework/studies/fit_evaluator.h"
#include "framework/studies/least_squares.h"

namespace blocksim {

namespace {

void check_problem(const std::vector<FitExperiment>& experiments, const std::vector<TunedParameter>& params) {
  if (params.empty()) throw InputError("nothing to fit: give at least one parameter to vary");
  if (experiments.empty()) throw InputError("nothing to fit to: no experiment");
  std::vector<std::string> names;
  for (const auto& p : params) {
    if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower < p.upper))
      throw InputError("parameter '" + p.name + "': the bounds must be finite with LO < HI");
    if (!(p.start >= p.lower && p.start <= p.upper))
      throw InputError("parameter '" + p.name + "': the start value is outside [LO, HI]");
    names.push_back(p.name);
  }
  for (const auto& x : experiments) check_fit_experiment(x, names);
}

// The central-difference Jacobian at x (row-major, residuals x parameters), its runs
// in one parallel batch; one-sided where x sits on a bound.
std::vector<double> difference_jacobian(FitEvaluator& evaluator, const std::vector<TunedParameter>& params,
                                        const std::vector<double>& x, double step_fraction) {
  const size_t n = params.size();
  std::vector<std::vector<double>> points{x};
  std::vector<double> spans(n);
  for (size_t j = 0; j < n; ++j) {
    double h = step_fraction * std::max(std::abs(x[j]), 0.01 * (params[j].upper - params[j].lower));
    std::vector<double> plus = x, minus = x;
    plus[j] = std::min(x[j] + h, params[j].upper);
    minus[j] = std::max(x[j] - h, params[j].lower);
    spans[j] = plus[j] - minus[j];
    points.push_back(plus);
    points.push_back(minus);
  }
  std::vector<const PointResiduals*> r = evaluator.evaluate(points, "jacobian");
  const size_t m = evaluator.residual_count();
  std::vector<double> jacobian(m * n);
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < m; ++i)
      jacobian[i * n + j] = (r[1 + 2 * j]->residuals[i] - r[2 + 2 * j]->residuals[i]) / spans[j];
  return jacobian;
}

// Stage 1: the tuner's global method on S from the start, then its BOBYQA for
// local_evals runs; returns the best point.
std::vector<double> derivative_free_stage(FitEvaluator& evaluator, const std::vector<TunedParameter>& params,
                                          const FitOptions& o, FitResult& result) {
  const int evals = o.global.empty() ? 0 : (o.global_evals > 0 ? o.global_evals : 30 * static_cast<int>(params.size()));
  TunerOptions t;
  t.global = o.global;
  t.local = "bobyqa";
  // Without local runs the tuner's local stage gets one: Levenberg-Marquardt does the rest.
  t.max_evals = evals + 1 + std::max(o.local_evals, o.global.empty() ? 1 : 0);
  t.global_evals = evals;
  t.seed = o.seed;
  const std::string stage = o.global.empty() ? "local bobyqa" : o.local_evals > 0 ? "global " + o.global + ", bobyqa"
                                                                                  : "global " + o.global;
  TuneResult r = minimize(
      params,
      [&](const std::vector<double>& x) {
        const PointResiduals& p = evaluator.at(x, stage);
        return std::pair<double, bool>(p.cost, p.ok);
      },
      t);
  result.global_stop = r.stop_reason;
  return evaluator.best();
}

// The residuals at x, and their difference Jacobian when `jacobian` is not null, for
// the least-squares stage. No exception leaves it (none may cross Ceres): an
// interrupt during the residuals is a failed point, one during the Jacobian a zero
// gradient (a failed evaluation there makes Ceres log an error); both end the solve
// (stop_requested), and fit() then reports the interrupt.
bool simulated_residuals(FitEvaluator& evaluator, const std::vector<TunedParameter>& params, double step_fraction,
                         const double* point, double* residuals, double* jacobian) {
  std::vector<double> x(point, point + params.size());
  try {
    const PointResiduals& r = evaluator.at(x, "levenberg-marquardt");
    std::copy(r.residuals.begin(), r.residuals.end(), residuals);
    if (!jacobian) return true;
    if (!r.ok) return false;  // no Jacobian where the runs fail: Ceres then takes the point as a failed step
    try {
      std::vector<double> J = difference_jacobian(evaluator, params, x, step_fraction);
      std::copy(J.begin(), J.end(), jacobian);
    } catch (const Interrupted&) {
      std::fill(jacobian, jacobian + r.residuals.size() * params.size(), 0.0);
    }
    return true;
  } catch (const Interrupted&) {
    return false;
  }
}

// Stage 2: Levenberg-Marquardt with bounds from x (least_squares.h, Ceres in its
// module), which it leaves at the estimate.
void least_squares_stage(FitEvaluator& evaluator, const std::vector<TunedParameter>& params, const FitOptions& o,
                         std::vector<double>& x, FitResult& result) {
  const auto& solver = load_module<LeastSquaresModule>("ceres", "fitting parameters (Levenberg-Marquardt)");
  LeastSquaresProblem problem;
  problem.residuals = static_cast<int>(evaluator.residual_count());
  problem.parameters = static_cast<int>(params.size());
  for (const auto& p : params) {
    problem.lower.push_back(p.lower);
    problem.upper.push_back(p.upper);
  }
  problem.evaluate = [&](const double* point, double* residuals, double* jacobian) {
    return simulated_residuals(evaluator, params, o.step_fraction, point, residuals, jacobian);
  };
  problem.stop_requested = [] { return interrupt_requested(); };
  problem.max_iterations = o.max_iterations;
  problem.function_tolerance = o.function_tolerance;
  problem.parameter_tolerance = o.parameter_tolerance;
  const LeastSquaresOutcome outcome = solver.solve(problem, x.data());
  result.iterations = outcome.iterations;
  result.stop_reason = outcome.stop_reason;
}

// The estimate x and what it gives: its residuals (recorded), the bounds it sits on,
// and its uncertainty from the difference Jacobian there.
void settle_estimate(FitEvaluator& evaluator, const std::vector<TunedParameter>& params, const FitOptions& o,
                     const std::vector<double>& x, FitResult& result) {
  // Ceres returns its best point; the record's best can only differ if every point failed.
  const PointResiduals& final_point = evaluator.at(x, "levenberg-marquardt");
  result.estimate = x;
  result.cost = final_point.cost;
  result.ok = final_point.ok;
  result.experiments = final_point.experiments;
  for (size_t j = 0; j < params.size(); ++j)
    result.at_bound.push_back(x[j] <= params[j].lower || x[j] >= params[j].upper);
  std::vector<double> J = difference_jacobian(evaluator, params, x, o.step_fraction);
  result.uncertainty = fit_uncertainty(J, final_point.residuals, static_cast<int>(params.size()), o.identifiability);
}

// The uncertainty of an estimate whose Jacobian was not run (an interrupted fit):
// every standard error infinite, no correlation, nothing flagged.
FitUncertainty not_computed(size_t residuals, size_t n) {
  FitUncertainty u;
  u.residuals = static_cast<int>(residuals);
  u.parameters = static_cast<int>(n);
  u.residual_variance = std::numeric_limits<double>::quiet_NaN();
  u.standard_errors.assign(n, std::numeric_limits<double>::infinity());
  u.correlation.assign(n, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
  u.unidentifiable.assign(n, false);
  return u;
}

}  // namespace

FitResult fit(const std::vector<FitExperiment>& experiments, const std::vector<TunedParameter>& params,
              const FitOptions& o) {
  check_problem(experiments, params);
  std::vector<std::string> names;
  for (const auto& p : params) names.push_back(p.name);
  const int n = static_cast<int>(params.size());
  const int global_budget = (o.global.empty() ? 0 : (o.global_evals > 0 ? o.global_evals : 30 * n)) + o.local_evals;
  FitEvaluator evaluator(experiments, names, o, 1 + global_budget + (o.max_iterations + 2) * (2 * n + 1));

  FitResult result;
  for (const auto& p : params) result.start.push_back(p.start);
  const PointResiduals& start = evaluator.at(result.start, "start");  // Interrupted: nothing to keep
  result.start_cost = start.cost;
  result.start_ok = start.ok;
  std::vector<double> x = result.start;
  try {
    const bool derivative_free = !o.global.empty() || o.local_evals > 0;
    if (derivative_free) x = derivative_free_stage(evaluator, params, o, result);
    throw_if_interrupted("fit interrupted");  // the tuner ends its search on one
    least_squares_stage(evaluator, params, o, x, result);
    throw_if_interrupted("fit interrupted");
    settle_estimate(evaluator, params, o, x, result);
  } catch (const Interrupted& e) {
    result.interrupted = e.signal();
    result.stop_reason = "interrupted (" + std::string(e.signal() == SIGTERM ? "SIGTERM" : "SIGINT") + ")";
    x = evaluator.best();
    const PointResiduals& best = evaluator.at(x, "interrupted");  // recorded: no run
    result.cost = best.cost;
    result.ok = best.ok;
    result.experiments = best.experiments;
    result.estimate = x;
    result.at_bound.clear();
    for (size_t j = 0; j < params.size(); ++j)
      result.at_bound.push_back(x[j] <= params[j].lower || x[j] >= params[j].upper);
    result.uncertainty = not_computed(evaluator.residual_count(), params.size());
  }
  result.evaluations = evaluator.evaluations();
  result.failed_evaluations = evaluator.failed();
  return result;
}

}  // namespace blocksim
