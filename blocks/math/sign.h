// Sign: the sign of the input, elementwise.
//   y = 1 for u > 0,  0 for u = 0,  -1 for u < 0
// With zero-crossing detection the output is a mode m in {-1, 0, 1} per element,
// switched where u crosses 0 (surface "zero" = u): y = m.
// Ports: in u (any width), out y (width of u). Modes: sign (width of u). No parameters.
// Partials: all 0 (y is the mode, constant between events).
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Sign : public Block {
 public:
  explicit Sign(const Params& p);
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
