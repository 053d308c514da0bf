#include "framework/solvers/ida_solver.h"

#include "framework/module.h"

namespace blocksim {
namespace {

const IdaModule& ida_module() {
  return load_module<IdaModule>("ida", "solving algebraic loops and --solver ida (SUNDIALS IDA)");
}

}  // namespace

const std::vector<int>& DaeProblem::root_directions() const {
  static const std::vector<int> none;
  return none;
}

std::unique_ptr<Solver> make_ida_solver(const SolverOptions& options, DaeProblem& problem) {
  return ida_module().for_dae(options, problem);
}

std::unique_ptr<Solver> make_ida_solver(const SolverOptions& options, OdeProblem& problem) {
  return ida_module().for_ode(options, problem);
}

}  // namespace blocksim
