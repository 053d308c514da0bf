// Constant: outputs a fixed vector, whatever the time.
//   y = value
// Ports: out y (width = number of entries of value). Parameters: value [-] (vector).
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class Constant : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Constant(const Params& p);
  void outputs(const Context& c) const override;

 private:
  std::vector<double> value_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
