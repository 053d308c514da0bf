// The <simulation> settings the editor's panel offers, with their units, defaults
// (SimulationOptions' and SolverOptions' own) and, for solver, linear_solver and
// jacobian, their choices from framework/solvers/solver_choices.h. The ranges are
// the loader's: the panel's values are checked by validating the edited text.
#pragma once

#include <nlohmann/json.hpp>

namespace blocksim::serve {

// [{"name", "unit", "default", "doc", "choices": [names] (for the choices)}]
nlohmann::json simulation_settings_json();

}  // namespace blocksim::serve
