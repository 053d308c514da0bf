// Initial states set from outside the diagram (`blocksim run --initial FILE`, an
// operating point from `blocksim trim`): values by state name, applied over the
// model's own initial states.
#pragma once

#include <string>
#include <vector>

#include "framework/error.h"

namespace blocksim {

class CompiledModel;

struct StateValue {
  std::string name;  // as CompiledModel::state_names() spells it: "plant/piston.x"
  double value = 0;
  SourceLocation where;  // the file line it came from, for messages
};

// The index of the state `name` in `names` (CompiledModel::state_names()), or -1.
int find_state(const std::vector<std::string>& names, const std::string& name);
// What to add to "no state 'NAME'": " (did you mean 'a', 'b'?)" with the nearest names,
// else " (states: ...)" with every one.
std::string state_suggestions(const std::vector<std::string>& names, const std::string& name);

// Writes each value into x (the model's state vector). InputError "FILE:LINE: error:
// no state 'NAME' (did you mean ...)" for a name the model does not have, or for a
// non-finite value.
void apply_state_values(const CompiledModel& model, const std::vector<StateValue>& values,
                        std::vector<double>& x);

}  // namespace blocksim
