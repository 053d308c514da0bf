// DotProduct: y = sum_i u1[i] u2[i] (Simulink's Dot Product, real signals).
// Ports: in u1, u2 (same width), out y (scalar).
// Partials: dy/du1[i] = u2[i], dy/du2[i] = u1[i].
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class DotProduct : public Block {
 public:
  explicit DotProduct(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  std::string check_widths(std::span<const int> input_widths) const override;

 private:
  InputPort u1_, u2_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
