#include "framework/simulation/model_dae.h"

#include <algorithm>

#include "framework/error.h"

namespace blocksim {

ModelDae::ModelDae(CompiledModel& model) : model_(model) {
  nominals_ = model.state_nominals();
  names_ = model.state_names();
  // A torn signal has no declared magnitude: see the tolerance note in ida_solver.h.
  nominals_.insert(nominals_.end(), static_cast<size_t>(model.num_algebraic()), 1.0);
  for (const auto& n : model.algebraic_names()) names_.push_back(n);
}

int ModelDae::residual(double t, const double* y, const double* yp, double* f) {
  const int nx = model_.num_states();
  const bool ok = model_.compute_residual(t, y, y + nx, f, f + nx);
  for (int i = 0; i < nx; ++i) f[i] -= yp[i];
  return ok ? 0 : 1;
}

void ModelDae::accept(double t, const double* y) {
  model_.set_algebraic(y + model_.num_states());
  model_.settle_loops(t, y);  // at worst keeps IDA's values
}

int ModelDae::roots(double t, const double* y, double* g) {
  model_.set_algebraic(y + model_.num_states());
  if (model_.num_algebraic() > 0) model_.settle_loops(t, y);
  return model_.compute_zero_crossings(t, y, g) ? 0 : -1;
}

std::string ModelDae::describe_algebraic(int k) const {
  return model_.algebraic_loops()[model_.loop_of_algebraic(k)].describe();
}

SolverMethod solver_method_for(const CompiledModel& model, const SolverOptions& options) {
  const auto& loops = model.algebraic_loops();
  const SolverMethod method = resolve_solver_method(options.method, !loops.empty());
  if (!loops.empty() && method != SolverMethod::Ida)
    throw InputError(loops.front().where,
                     loops.front().describe() + ": solver '" + std::string(name_of(method)) +
                         "' cannot solve algebraic loops; use ida, the default for a diagram with loops "
                         "(or break the loop with a block that has state, e.g. an Integrator)");
  return method;
}

}  // namespace blocksim
