// Shared by the elementwise multi-input blocks (Sum, Product, MinMax, Switch): their
// inputs inherit widths independently, so the compiler asks them, through
// Block::check_widths, whether the widths it resolved agree.
#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

// "" when the inputs at `ports` (indices into `inputs`) all have one width, else a
// message naming the first pair that differs and how to fix it.
inline std::string equal_widths(const std::vector<InputDecl>& inputs, std::span<const int> widths,
                                std::initializer_list<int> ports) {
  const int first = *ports.begin();
  for (int p : ports) {
    if (widths[p] == widths[first]) continue;
    return "inputs must have equal widths, but '" + inputs[first].name + "' has width " +
           std::to_string(widths[first]) + " and '" + inputs[p].name + "' has width " +
           std::to_string(widths[p]) + "; connect signals of one width (a Mux or Demux reshapes)";
  }
  return "";
}

// The same check over every input.
inline std::string equal_widths(const std::vector<InputDecl>& inputs, std::span<const int> widths) {
  for (size_t p = 1; p < inputs.size(); ++p)
    if (widths[p] != widths[0]) return equal_widths(inputs, widths, {0, static_cast<int>(p)});
  return "";
}

}  // namespace blocksim::blocks
