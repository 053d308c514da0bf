// RateLimiter: follows its input no faster than given rates (continuous form).
//   dy/dt = clamp((u - y)/tau, falling, rising)
// A first-order lag of time constant tau whose slope is limited: for tau much smaller
// than the signal's time scale it tracks u, and it keeps the model an ODE (no
// memory of the previous step, as a discrete rate limiter would need).
// Ports: in u (scalar), out y (scalar; the state, so no direct feedthrough).
// States: y (starts at u(t0)). Parameters: rising [1/s] (>= 0, may be inf),
// falling [1/s] (<= 0, may be -inf), tau [s] (> 0). Rates are in units of u per second.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class RateLimiter : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit RateLimiter(const Params& p);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void initialize(const Context& c) const override;

 private:
  double rising_;
  double falling_;
  double tau_;
  InputPort u_;
  OutputPort y_;
  State y_state_;
};

}  // namespace blocksim::blocks
