// Terminator: absorbs a signal that nothing else uses, so it counts as connected.
//   (no equation)
// Ports: in u (any width), no outputs. No parameters.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Terminator : public Block {
 public:
  explicit Terminator(const Params& p);
  void outputs(const Context& c) const override;
};

}  // namespace blocksim::blocks
