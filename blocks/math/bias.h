// Bias: y = u + bias, elementwise (Simulink's Bias).
// Ports: in u (any width), out y (width of u).
// Parameters: bias [units of u].
// Partials: dy[i]/du[i] = 1.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Bias : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Bias(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double bias_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
