// Quantizer: rounds its input to a multiple of the interval q, elementwise
// (Simulink's Quantizer, round half away from zero):
//   y = q * round(u / q)
// The level k (y = k q) is a mode per element, held between events. Surfaces
// "down" = u - (k - 1/2) q and "up" = u - (k + 1/2) q locate the next boundary.
// update_modes is absolute, so calling it again changes nothing (idempotent): at a
// located crossing of the boundary (j + 1/2) q, j = floor(u/q), the level is j + 1
// rising and j falling; otherwise, if u has left [k - 1/2, k + 1/2] q, which a jump
// of the input across several levels does, the level is round(u/q) directly.
// Ports: in u (any width), out y (width of u). Modes: level (width of u).
// Parameters: q [units of u] > 0.
// Partials: dy/du = 0 (piecewise constant).
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Quantizer : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Quantizer(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

  // The level a Quantizer in level `current` goes to for input u, given the
  // directions of the located crossings of its surfaces (0: none).
  static int next_level(double u, double q, int current, int crossed_down, int crossed_up);

 private:
  double q_;
  InputPort u_;
  OutputPort y_;
  ZeroCrossing down_, up_;
  Mode level_;
};

}  // namespace blocksim::blocks
