// Integrator: integrates its input, optionally held between limits.
//   dx/dt = u,  except dx/dt = 0 when x >= upper and u > 0, or x <= lower and u < 0
//   y     = clamp(x, lower, upper)
// Ports: in u (width), out y (width; no direct feedthrough, which is what breaks
// algebraic loops). States: x (width, starts at x0).
// Parameters: x0 [-], upper [-] (may be inf), lower [-] (may be -inf), width [-],
//   reset [-]: none (default), or rising, falling, either: then two more inputs,
//   `reset` (scalar trigger) and `x0` (width; the value after a reset): when the
//   trigger crosses 0 in that direction (a located zero crossing, surface "reset"),
//   the state jumps to x0's value just before the event (clamped to the limits).
//   A bouncing ball: v = Integrator(reset=falling) with trigger the height and
//   x0 = -e*v.
// Partials: dy[i]/dx[i] = 1 inside [lower, upper], else 0; d(dx[i]/dt)/du[i] = 1, or
//   0 while held at a limit. The reset inputs act only at events: no partials.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Integrator : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Integrator(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void derivatives(const Context& c) const override;
  void zero_crossings(const Context& c) const override;
  void on_crossing(const Context& c) const override;

 private:
  double lower_;
  double upper_;
  InputPort u_;
  OutputPort y_;
  State x_;
  bool resettable_ = false;
  InputPort reset_, x0_;
  ZeroCrossing reset_zc_;
};

}  // namespace blocksim::blocks
