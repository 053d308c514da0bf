// Sign: the sign of the input, elementwise.
//   y = 1 for u > 0,  0 for u = 0,  -1 for u < 0
// Ports: in u (any width), out y (width of u). No parameters.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Sign : public Block {
 public:
  explicit Sign(const Params& p);
  void outputs(const Context& c) const override;

 private:
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
