// Clock: outputs the simulation time.
//   y = t
// Ports: out y [s] (scalar). No parameters.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Clock : public Block {
 public:
  explicit Clock(const Params& p);
  void outputs(const Context& c) const override;

 private:
  OutputPort y_;
};

}  // namespace blocksim::blocks
