// Saturation: limits its input to a range, elementwise.
//   y = clamp(u, lower, upper)
// With zero-crossing detection the formula is chosen by a mode per element (-1 at
// the lower limit, 0 linear, +1 at the upper limit), fixed within a solver step and
// switched where u crosses a limit (surfaces "lower" = u - lower, "upper" = u - upper):
//   mode -1: y = lower,  0: y = u,  +1: y = upper.
// Ports: in u (any width), out y (width of u). Modes: region (width of u).
// Parameters: lower [-] (may be -inf), upper [-] (may be inf), lower <= upper.
// Partials (of the current mode's formula): dy[i]/du[i] = 1 in mode 0, else 0.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Saturation : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Saturation(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  double lower_;
  double upper_;
  InputPort u_;
  OutputPort y_;
  ZeroCrossing lower_zc_, upper_zc_;
  Mode region_;
};

}  // namespace blocksim::blocks
