// P: proportional controller, elementwise.
//   y = Kp * u
// Ports: in u (any width, the error), out y (width of u). Parameters: Kp [-].
// Partials: dy[i]/du[i] = Kp.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class P : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit P(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double kp_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
