// ZeroOrderHold: samples its input at each hit and holds it until the next.
//   y[k] = u(t_k),  t_k = offset + k*Ts
// It takes an input of any rate (continuous, or another discrete rate): it is how a
// discrete part reads a continuous signal (an ADC), and one of the two explicit rate
// transitions. RateTransition is the same block under the name Simulink users look
// for: its output runs at its own Ts, sampling a faster input or holding a slower one.
// Ports: in u (any width, any rate), out y (width of u). Parameters: Ts [s], offset [s].
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class ZeroOrderHold : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit ZeroOrderHold(const Params& p);
  void outputs(const Context& c) const override;

 private:
  InputPort u_;
  OutputPort y_;
};

class RateTransition : public ZeroOrderHold {
 public:
  using ZeroOrderHold::ZeroOrderHold;
};

}  // namespace blocksim::blocks
