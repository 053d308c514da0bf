// UnitDelay: the input of the previous sample hit, elementwise (z^-1).
//   y[k] = x[k],  x[k+1] = u[k],  x[0] = x0
// No direct feedthrough, so it breaks a loop of discrete blocks.
// Ports: in u (any width, at the block's rate), out y (width of u).
// Discrete states: x (width of u). Parameters: x0 [-], Ts [s], offset [s].
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class UnitDelay : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit UnitDelay(const Params& p);
  void outputs(const Context& c) const override;
  void update(const Context& c) const override;

 private:
  InputPort u_;
  OutputPort y_;
  DiscreteState x_;
};

}  // namespace blocksim::blocks
