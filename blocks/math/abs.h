// Abs: absolute value, elementwise.
//   y = |u|
// Ports: in u (any width), out y (width of u). No parameters.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Abs : public Block {
 public:
  explicit Abs(const Params& p);
  void outputs(const Context& c) const override;

 private:
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
