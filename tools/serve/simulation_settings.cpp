#include "tools/serve/simulation_settings.h"

#include <sstream>

#include "framework/simulation/options.h"
#include "framework/solvers/solver_choices.h"

namespace blocksim::serve {

namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

template <typename E>
nlohmann::json choices_of(E) {
  nlohmann::json names = nlohmann::json::array();
  for (const auto& entry : choice_table(E{}).entries) names.push_back(std::string(entry.name));
  return names;
}

}  // namespace

nlohmann::json simulation_settings_json() {
  const SimulationOptions sim;
  const SolverOptions& solver = sim.solver;
  auto number = [](const char* name, const char* unit, double value, const char* doc) {
    return nlohmann::json{{"name", name}, {"unit", unit}, {"default", number_text(value)}, {"doc", doc}};
  };
  auto choice = [](const char* name, nlohmann::json choices, const char* doc) {
    return nlohmann::json{{"name", name}, {"unit", ""}, {"default", "auto"}, {"doc", doc}, {"choices", std::move(choices)}};
  };
  return nlohmann::json::array({
      choice("solver", choices_of(SolverMethod{}), "integration method"),
      number("t_start", "s", sim.t0, "start time"),
      number("t_end", "s", sim.t_end, "end time"),
      number("rtol", "", solver.rtol, "relative tolerance"),
      number("atol", "", solver.atol, "absolute tolerance per unit of nominal; 0: same as rtol"),
      number("output_interval", "s", sim.output_interval, "time between output rows"),
      number("max_step", "s", solver.max_step, "largest solver step; 0: unlimited"),
      number("fixed_step", "s", solver.fixed_step, "rk4's step"),
      number("max_steps", "", static_cast<double>(solver.max_steps), "solver steps allowed per output interval"),
      choice("linear_solver", choices_of(LinearSolverKind{}), "cvode-bdf's linear solver"),
      choice("jacobian", choices_of(JacobianKind{}), "how the Jacobian is formed"),
  });
}

}  // namespace blocksim::serve
