#include "framework/solvers/solver.h"

#include <algorithm>

#include "framework/error.h"
#include "framework/solvers/backends.h"
#include "framework/solvers/ida_solver.h"

namespace blocksim {

SolverMethod resolve_solver_method(SolverMethod requested, bool algebraic_loops) {
  if (requested != SolverMethod::Auto) return requested;
  return algebraic_loops ? SolverMethod::Ida : SolverMethod::CvodeBdf;
}

const std::vector<int>& OdeProblem::root_directions() const {
  static const std::vector<int> none;
  return none;
}

const std::vector<int>& Solver::roots_found() const {
  static const std::vector<int> none;
  return none;
}

SolverStats& SolverStats::operator+=(const SolverStats& o) {
  steps += o.steps;
  rhs_evals += o.rhs_evals;
  jac_evals += o.jac_evals;
  error_test_failures += o.error_test_failures;
  nonlinear_failures += o.nonlinear_failures;
  restarts += o.restarts;
  root_evals += o.root_evals;
  jac_seconds += o.jac_seconds;
  return *this;
}

std::unique_ptr<Solver> make_solver(const SolverOptions& options, OdeProblem& problem) {
  SolverOptions resolved = options;
  resolved.method = resolve_solver_method(options.method, /*algebraic_loops=*/false);
  switch (resolved.method) {
    case SolverMethod::Ida: return make_ida_solver(resolved, problem);
    case SolverMethod::Rk4: return make_rk4_solver(resolved, problem);
    default: return make_cvode_solver(resolved, problem);
  }
}

}  // namespace blocksim
