#include "framework/simulation/state_values.h"

#include <algorithm>
#include <cmath>

#include "framework/model/compiled_model.h"
#include "framework/near_names.h"

namespace blocksim {

void apply_state_values(const CompiledModel& model, const std::vector<StateValue>& values,
                        std::vector<double>& x) {
  const auto& names = model.state_names();
  for (const StateValue& v : values) {
    auto it = std::find(names.begin(), names.end(), v.name);
    if (it == names.end()) {
      auto near = near_names(v.name, names);
      throw InputError(v.where, "no state '" + v.name + "' in this diagram" +
                                    (near.empty() ? " (states: " + quoted_list(names) + ")"
                                                  : " (did you mean " + quoted_list(near) + "?)"));
    }
    if (!std::isfinite(v.value))
      throw InputError(v.where, "initial value of state '" + v.name + "' is not finite");
    x[static_cast<size_t>(it - names.begin())] = v.value;
  }
}

}  // namespace blocksim
