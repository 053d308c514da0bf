// Abs: absolute value, elementwise.
//   y = |u|
// With zero-crossing detection the sign of u is a mode m = +-1 per element, switched
// where u crosses 0 (surface "zero" = u): y = m*u.
// Ports: in u (any width), out y (width of u). Modes: sign (width of u). No parameters.
// Partials (of the current mode's formula): dy[i]/du[i] = m[i].
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Abs : public Block {
 public:
  explicit Abs(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  InputPort u_;
  OutputPort y_;
  ZeroCrossing zero_;
  Mode sign_;
};

}  // namespace blocksim::blocks
