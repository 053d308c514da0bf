#include "blocks/math/min_max.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "blocks/equal_widths.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void MinMax::declare_params(ParamSchema& s) {
  s.text("function", "min", "\"min\" or \"max\"", checks::one_of({"min", "max"}))
      .integer("inputs", "2", "number of inputs", checks::port_count(2));
}

MinMax::MinMax(const Params& p) : max_(p.text("function") == "max") {
  for (int i = 1; i <= p.integer("inputs"); ++i)
    in_.push_back(declare_input("in" + std::to_string(i), Width::inherited()));
  y_ = declare_output("y", Width::of(in_[0]), Depends::all_inputs());
  declare_partials();
}

void MinMax::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  auto first = c.in_vec(in_[0]);
  std::copy(first.begin(), first.end(), y.begin());
  for (size_t k = 1; k < in_.size(); ++k) {
    auto u = c.in_vec(in_[k]);
    assert(u.size() == y.size() && "MinMax inputs must have equal widths");
    for (size_t i = 0; i < y.size(); ++i) y[i] = max_ ? std::max(y[i], u[i]) : std::min(y[i], u[i]);
  }
}

std::string MinMax::check_widths(std::span<const int> widths) const {
  return equal_widths(inputs(), widths);
}

void MinMax::partials(const Context& c, const Partials& p) const {
  const size_t n = c.out_vec(y_).size();
  for (size_t i = 0; i < n; ++i) {
    // The same comparisons as outputs: a later input wins only when strictly beyond.
    size_t best = 0;
    for (size_t k = 1; k < in_.size(); ++k) {
      const double u = c.in_vec(in_[k])[i], b = c.in_vec(in_[best])[i];
      if (max_ ? b < u : u < b) best = k;
    }
    p.dy_du(y_, in_[best], static_cast<int>(i), static_cast<int>(i)) = 1.0;
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::MinMax, "MinMax", "math",
                        "y = min or max of the inputs, elementwise")
