// Relay: an on/off switch with hysteresis (Simulink's Relay).
//   on  when u >= on_point (while off),  off when u <= off_point (while on)
//   y = on_value while on, off_value while off
// The state (on or off) is a mode; the surface "switch" is u - on_point while off and
// u - off_point while on, so the solver locates exactly the crossing that flips it.
// At the start the relay is on if u >= on_point, else off.
// Ports: in u (scalar), out y (scalar). Modes: on (0 or 1).
// Parameters: on_point [-], off_point [-] (<= on_point), on_value [-], off_value [-].
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Relay : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Relay(const Params& p);
  void outputs(const Context& c) const override;
  void initialize(const Context& c) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  double on_point_, off_point_, on_value_, off_value_;
  InputPort u_;
  OutputPort y_;
  ZeroCrossing switch_;
  Mode on_;
};

}  // namespace blocksim::blocks
