#include "framework/loader/recipe.h"

#include "framework/expression.h"
#include "framework/loader/parameter_scope.h"
#include "framework/simulation/validate.h"

namespace blocksim {
namespace {

// A solver choice's attribute, if given; InputError at the <simulation> line otherwise.
template <typename E>
void choice(const SourceLocation& where, const char* attr, const std::string* text, E& target) {
  if (!text) return;
  try {
    target = parse_choice<E>(*text);
  } catch (const InputError& e) {
    throw InputError(where, std::string("<simulation> ") + attr + ": " + e.message());
  }
}

}  // namespace

void apply_simulation_attributes(const DiagramRecipe& recipe, const ParameterScope& scope, SimulationOptions& sim) {
  const SourceLocation& where = recipe.simulation_where;
  auto text = [&](const char* attr) -> const std::string* {
    for (const auto& [name, value] : recipe.simulation)
      if (name == attr) return &value;
    return nullptr;
  };
  auto number = [&](const char* attr, double& target) {
    const std::string* v = text(attr);
    if (!v) return;
    try {
      target = scope.evaluate(*v);
    } catch (const ParamError& e) {
      throw InputError(where, std::string("<simulation> ") + attr + ": " + e.what() + scope.did_you_mean(e));
    }
    // Checked here, before a cast or a solver sees it, so the error has its line.
    if (std::string why = setting_problem(attr, target); !why.empty())
      throw InputError(where, std::string("<simulation> ") + attr + " " + why);
  };
  number("t_start", sim.t0);
  number("t_end", sim.t_end);
  number("rtol", sim.solver.rtol);
  number("atol", sim.solver.atol);
  number("output_interval", sim.output_interval);
  number("max_step", sim.solver.max_step);
  number("fixed_step", sim.solver.fixed_step);
  double max_steps = static_cast<double>(sim.solver.max_steps);
  number("max_steps", max_steps);
  sim.solver.max_steps = static_cast<long>(max_steps);  // a whole number in range: setting_problem()
  choice(where, "solver", text("solver"), sim.solver.method);
  choice(where, "linear_solver", text("linear_solver"), sim.solver.linear_solver);
  choice(where, "jacobian", text("jacobian"), sim.solver.jacobian);
  if (const std::string* v = text("output_times")) {
    try {
      sim.output_times = evaluate_expressions(*v, scope.lookup_function());
    } catch (const ParamError& e) {
      throw InputError(where, std::string("<simulation> output_times: ") + e.what() + scope.did_you_mean(e));
    }
  }
  // The relations (t_end after t_start, output times in the span, rk4's step count).
  try {
    validate(sim);
  } catch (const InputError& e) {
    throw InputError(where, "<simulation> " + e.message());
  }
}

}  // namespace blocksim
