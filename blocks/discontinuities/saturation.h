// Saturation: limits its input to a range, elementwise.
//   y = clamp(u, lower, upper)
// Ports: in u (any width), out y (width of u).
// Parameters: lower [-] (may be -inf), upper [-] (may be inf), lower <= upper.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Saturation : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Saturation(const Params& p);
  void outputs(const Context& c) const override;

 private:
  double lower_;
  double upper_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
