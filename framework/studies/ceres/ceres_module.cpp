// The module "ceres": least_squares.h's problem solved by Ceres. What the solver is
// asked for (and why) is fit.cpp's; this file only translates the problem.
#include <ceres/ceres.h>

#include <algorithm>

#include "framework/module_entry.h"
#include "framework/studies/least_squares.h"

namespace blocksim {
namespace {

// The residuals as one Ceres residual block over one parameter block.
class CallbackResiduals : public ceres::CostFunction {
 public:
  explicit CallbackResiduals(const LeastSquaresProblem& problem) : problem_(problem) {
    set_num_residuals(problem.residuals);
    mutable_parameter_block_sizes()->push_back(problem.parameters);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    return problem_.evaluate(parameters[0], residuals, jacobians ? jacobians[0] : nullptr);
  }

 private:
  const LeastSquaresProblem& problem_;
};

// Ends Ceres' iterations once the caller asks.
class StopWhenRequested : public ceres::IterationCallback {
 public:
  explicit StopWhenRequested(const LeastSquaresProblem& problem) : problem_(problem) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return problem_.stop_requested && problem_.stop_requested() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const LeastSquaresProblem& problem_;
};

LeastSquaresOutcome solve_with_ceres(const LeastSquaresProblem& p, double* x) {
  ceres::Problem problem;
  problem.AddResidualBlock(new CallbackResiduals(p), nullptr, x);
  for (int j = 0; j < p.parameters; ++j) {
    problem.SetParameterLowerBound(x, j, p.lower[static_cast<size_t>(j)]);
    problem.SetParameterUpperBound(x, j, p.upper[static_cast<size_t>(j)]);
  }
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = p.max_iterations;
  options.function_tolerance = p.function_tolerance;
  options.parameter_tolerance = p.parameter_tolerance;
  options.num_threads = 1;  // the runs of a Jacobian are what runs in parallel
  // With bounds Ceres would follow each step with a projected line search, a
  // Jacobian (2n runs) per trial point: the trust region alone is enough.
  options.max_num_line_search_step_size_iterations = 0;
  options.logging_type = ceres::SILENT;
  StopWhenRequested stop(p);
  options.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {static_cast<int>(summary.iterations.size()) - 1,
          ceres::TerminationTypeToString(summary.termination_type) + std::string(": ") + summary.message};
}

constexpr LeastSquaresModule kCeresModule{solve_with_ceres};

}  // namespace
}  // namespace blocksim

BLOCKSIM_DEFINE_MODULE(ceres, blocksim::kCeresModule)
