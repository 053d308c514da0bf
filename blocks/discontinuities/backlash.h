// Backlash: play of total width w between a driving member u and a driven one y
// (gears, a lead screw), the ideal backlash ("hysteresis") of M. Nordin and
// P.-O. Gutman, "Controlling mechanical systems with backlash - a survey",
// Automatica 38 (2002), section 2.2, as Simulink's Backlash computes it:
//   y = clamp(y_prev, u - w/2, u + w/2)
// with y_prev the output at the previous major step (the engine's record of y,
// framework/history_block.h; y0 at the start): held while u moves inside the play,
// dragged at distance w/2 once u pushes against either side.
// Modes: contact (+1 pushed up: y = u - w/2; 0 in the play: y = y_prev; -1 pushed
// down: y = u + w/2), switched at the edges of the play, the surfaces
// "upper" = u - w/2 - y_prev and "lower" = u + w/2 - y_prev, located by the solver.
// A reversal of u is where "upper" (or "lower") comes back to zero: at a corner of
// u that is a solver stop (a triangle wave), exact; inside a smooth step, y holds
// the value of the last step before the turn, so the held value is low by at most u's
// travel over one step (bound it with max_step).
// Ports: in u (scalar), out y (scalar, the unit of u).
// Parameters: width w [-] >= 0 (deadband width), y0 [-] (initial output).
// Partials: dy/du = 1 in contact, 0 in the play.
#pragma once

#include "framework/block.h"
#include "framework/history_block.h"

namespace blocksim::blocks {

class Backlash : public Block, public HistoryBlock {
 public:
  static void declare_params(ParamSchema& s);
  explicit Backlash(const Params& p);
  void outputs(const Context& c) const override;
  void initialize(const Context& c) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double held(const Context& c) const { return previous_step(c, past_, y0_); }
  int contact_from(double gap) const;  // the side u - y_prev presses on, or 0
  double half_width_, y0_;
  InputPort u_;
  OutputPort y_;
  ZeroCrossing upper_, lower_;
  Mode contact_;
  History past_;
};

}  // namespace blocksim::blocks
