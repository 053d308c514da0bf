// Sum: adds and subtracts its inputs elementwise, one input per sign.
//   y = s1*in1 + s2*in2 + ... + sN*inN,  si = +1 or -1 from `signs`
// Ports: in in1..inN (any width, all the same), out y (width of in1).
// Parameters: signs [-] (text of '+' and '-', one per input, e.g. "+-").
// Partials: dy[i]/dink[i] = sk.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class Sum : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Sum(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  std::string check_widths(std::span<const int> widths) const override;

 private:
  std::vector<double> sign_;
  std::vector<InputPort> in_;
  OutputPort y_;
  // The first two signs and ports again, in the object: the two-input case (every
  // Sum of the shipped diagrams) then reads no other heap block, which a model of
  // thousands of blocks pays for in cache misses.
  double sign1_ = 1.0, sign2_ = 1.0;
  InputPort in1_, in2_;
};

}  // namespace blocksim::blocks
