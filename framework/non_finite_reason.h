// A block whose output can turn non-finite for a reason it can name (a function
// outside its domain: log of a negative number) inherits ExplainsNonFinite beside
// Block. When the engine finds the first non-finite output of a run it asks the
// block that wrote it, at the same inputs, and the run's failure message carries the
// answer: "non-finite output 'f.y' (log of u = -0.5: outside its domain u > 0) = nan
// at t = 1.2" (framework/model/compiled_model.cpp, check_outputs).
#pragma once

#include <string>

#include "framework/block.h"

namespace blocksim {

class ExplainsNonFinite {
 public:
  virtual ~ExplainsNonFinite() = default;
  // Why output `port`, element `element`, is not finite at c's inputs; "" when the
  // block cannot tell.
  virtual std::string why_not_finite(const Context& c, OutputPort port, int element) const = 0;
};

}  // namespace blocksim
