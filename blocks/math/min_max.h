// MinMax: the smallest or largest of its inputs, elementwise.
//   y = min(in1, ..., inN)  or  y = max(in1, ..., inN)
// Ports: in in1..inN (any width, all the same), out y (width of in1).
// Parameters: function [-] ("min" or "max"), inputs [-] (N >= 2).
// Partials: dy[i]/dink[i] = 1 for the input that gives y[i] (the first one on a tie,
// as outputs picks it), 0 for the others.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class MinMax : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit MinMax(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  std::string check_widths(std::span<const int> widths) const override;

 private:
  bool max_;
  std::vector<InputPort> in_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
