// Gain: multiplies its input by a constant, elementwise.
//   y = K * u
// Ports: in u (any width), out y (width of u). Parameters: K [-].
// Partials: dy[i]/du[i] = K.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Gain : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Gain(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double k_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
