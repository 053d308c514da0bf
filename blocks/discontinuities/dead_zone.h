// DeadZone: zero output inside a band, the input shifted by the band edge outside it.
//   y = 0 for start <= u <= end,  u - end for u > end,  u - start for u < start
// With zero-crossing detection a mode per element (-1 below, 0 inside, +1 above the
// band) chooses the formula, switched where u crosses an edge (surfaces "start" =
// u - start, "end" = u - end).
// Ports: in u (any width), out y (width of u). Modes: region (width of u).
// Parameters: start [-], end [-], start <= end.
// Partials (of the current mode's formula): dy[i]/du[i] = 0 inside the band, else 1.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class DeadZone : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit DeadZone(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  double start_;
  double end_;
  InputPort u_;
  OutputPort y_;
  ZeroCrossing start_zc_, end_zc_;
  Mode region_;
};

}  // namespace blocksim::blocks
