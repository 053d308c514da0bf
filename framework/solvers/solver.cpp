#include "framework/solvers/solver.h"

#include <algorithm>

#include "framework/error.h"
#include "framework/solvers/backends.h"
#include "framework/solvers/ida_solver.h"

namespace blocksim {

const std::vector<std::string>& solver_methods() {
  static const std::vector<std::string> methods{"auto", "cvode-bdf", "cvode-adams", "ida", "rk4"};
  return methods;
}

const std::vector<std::string>& linear_solvers() {
  static const std::vector<std::string> names{"auto", "dense", "band", "klu"};
  return names;
}

const std::vector<std::string>& jacobian_kinds() {
  static const std::vector<std::string> names{"auto", "analytic", "fd"};
  return names;
}

void check_jacobian_kind(const std::string& kind) {
  const auto& names = jacobian_kinds();
  if (std::find(names.begin(), names.end(), kind) != names.end()) return;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown Jacobian '" + kind + "' (Jacobians: " + list + ")");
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
  const auto& ls = linear_solvers();
  if (std::find(ls.begin(), ls.end(), options.linear_solver) == ls.end()) {
    std::string list;
    for (const auto& l : ls) list += (list.empty() ? "" : ", ") + l;
    throw InputError("unknown linear solver '" + options.linear_solver + "' (linear solvers: " + list + ")");
  }
  check_jacobian_kind(options.jacobian);
  if (options.method == "auto") {  // an ODE: no algebraic loops
    SolverOptions bdf = options;
    bdf.method = "cvode-bdf";
    return make_cvode_solver(bdf, problem);
  }
  if (options.method == "cvode-bdf" || options.method == "cvode-adams")
    return make_cvode_solver(options, problem);
  if (options.method == "ida") return make_ida_solver(options, problem);
  if (options.method == "rk4") return make_rk4_solver(options, problem);
  std::string list;
  for (const auto& m : solver_methods()) list += (list.empty() ? "" : ", ") + m;
  throw InputError("unknown solver '" + options.method + "' (solvers: " + list + ")");
}

}  // namespace blocksim
