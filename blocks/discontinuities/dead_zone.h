// DeadZone: zero output inside a band, the input shifted by the band edge outside it.
//   y = 0 for start <= u <= end,  u - end for u > end,  u - start for u < start
// Ports: in u (any width), out y (width of u). Parameters: start [-], end [-], start <= end.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class DeadZone : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit DeadZone(const Params& p);
  void outputs(const Context& c) const override;

 private:
  double start_;
  double end_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
