#include "blocks/math/sum.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "blocks/equal_widths.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Sum::declare_params(ParamSchema& s) {
  s.text("signs", "++", "one '+' or '-' per input, in port order", checks::chars_in("+-"));
}

Sum::Sum(const Params& p) {
  for (char sign : p.text("signs")) {
    sign_.push_back(sign == '+' ? 1.0 : -1.0);
    in_.push_back(declare_input("in" + std::to_string(in_.size() + 1), Width::inherited()));
  }
  y_ = declare_output("y", Width::of(in_[0]), Depends::all_inputs());
}

void Sum::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  std::fill(y.begin(), y.end(), 0.0);
  for (size_t k = 0; k < in_.size(); ++k) {
    auto u = c.in_vec(in_[k]);
    assert(u.size() == y.size() && "Sum inputs must have equal widths");
    for (size_t i = 0; i < y.size(); ++i) y[i] += sign_[k] * u[i];
  }
}

std::string Sum::check_widths(std::span<const int> widths) const {
  return equal_widths(inputs(), widths);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Sum, "Sum", "math",
                        "y = sum of the inputs, each signed by `signs` (\"+-\": in1 - in2)")
