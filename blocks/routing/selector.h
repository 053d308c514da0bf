// Selector: picks elements of its input by index (Simulink's Selector, one-based).
//   y[k] = u[index[k] - 1]
// An index may repeat and come in any order.
// Ports: in u (any width), out y (width = number of indices).
// Parameters: indices [-] (vector of whole numbers >= 1, each at most u's width).
// Partials: dy[k]/du[index[k]-1] = 1.
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class Selector : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Selector(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  std::string check_widths(std::span<const int> input_widths) const override;

 private:
  std::vector<int> indices_;  // zero-based
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
