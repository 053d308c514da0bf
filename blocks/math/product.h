// Product: multiplies and divides its inputs elementwise, one input per operator.
//   y = in1 o1 in2 o2 ... inN,  starting from 1; '*' multiplies, '/' divides
// Ports: in in1..inN (any width, all the same), out y (width of in1).
// Parameters: ops [-] (text of '*' and '/', one per input, e.g. "*/" = in1/in2).
// Partials: dy[i]/dink[i] = y[i]/ink[i] for '*', -y[i]/ink[i] for '/', formed as the
// product of the other factors (so an input at 0 is no division by zero).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class Product : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Product(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  std::string check_widths(std::span<const int> widths) const override;

 private:
  std::vector<bool> divide_;
  std::vector<InputPort> in_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
