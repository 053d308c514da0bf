// A test block that counts its evaluations: y = 2 u, and ++*calls in every outputs().
// For tests of which blocks an evaluation runs (the outputs memo, the surfaces).
#pragma once

#include "framework/block.h"

namespace blocksim::testing {

class Counting : public Block {
 public:
  explicit Counting(int* calls) : calls_(calls) {
    u_ = declare_input("u");
    y_ = declare_output("y", 1, Depends::all_inputs());
  }
  void outputs(const Context& c) const override {
    ++*calls_;
    c.out(y_) = 2 * c.in(u_);
  }

 private:
  int* calls_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::testing
