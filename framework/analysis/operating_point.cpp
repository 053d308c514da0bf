#include "framework/analysis/operating_point.h"

#include <algorithm>

#include "framework/error.h"
#include "framework/simulation/model_ode.h"
#include "framework/solvers/solver.h"

namespace blocksim::analysis {

std::vector<double> state_vector(CompiledModel& model, const OperatingPoint& op) {
  std::vector<double> x = model.initial_states(op.time);
  apply_state_values(model, op.states, x);
  return x;
}

OperatingPoint operating_point_of(const CompiledModel& model, double t, const std::vector<double>& x) {
  OperatingPoint op{t, {}};
  for (int i = 0; i < model.num_states(); ++i) op.states.push_back({model.state_names()[i], x[i], {}});
  return op;
}

OperatingPoint snapshot(CompiledModel& model, const SimulationOptions& options, double t) {
  if (!(t >= options.t0)) throw InputError("--at-time must be at or after the start time " + std::to_string(options.t0));
  std::vector<double> x = model.initial_states(options.t0);
  apply_state_values(model, options.initial_values, x);
  if (t > options.t0 && model.num_states() > 0) {
    ModelOde ode(model);
    if (model.num_algebraic() > 0)
      throw InputError("--at-time: the diagram has algebraic loops; a snapshot needs an ODE (give the states with --initial)");
    std::unique_ptr<Solver> solver = make_solver(options.solver, ode);
    std::vector<double> stops = model.discontinuities(options.t0, t);
    stops.push_back(t);
    double now = options.t0;
    for (double stop : stops) {
      if (stop <= now) continue;
      solver->reset(now, x.data());
      solver->advance(stop, stop, x.data());
      now = stop;
    }
  }
  return operating_point_of(model, t, x);
}

}  // namespace blocksim::analysis
