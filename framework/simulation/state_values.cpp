#include "framework/simulation/state_values.h"

#include <algorithm>
#include <cmath>

#include "framework/model/compiled_model.h"
#include "framework/near_names.h"

namespace blocksim {

int find_state(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string state_suggestions(const std::vector<std::string>& names, const std::string& name) {
  auto near = near_names(name, names);
  return near.empty() ? " (states: " + quoted_list(names) + ")" : " (did you mean " + quoted_list(near) + "?)";
}

void apply_state_values(const CompiledModel& model, const std::vector<StateValue>& values,
                        std::vector<double>& x) {
  const auto& names = model.state_names();
  for (const StateValue& v : values) {
    const int i = find_state(names, v.name);
    if (i < 0)
      throw InputError(v.where, "no state '" + v.name + "' in this diagram" + state_suggestions(names, v.name));
    if (!std::isfinite(v.value))
      throw InputError(v.where, "initial value of state '" + v.name + "' is not finite");
    x[static_cast<size_t>(i)] = v.value;
  }
}

}  // namespace blocksim
