#include "blocks/math/product.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "blocks/equal_widths.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Product::declare_params(ParamSchema& s) {
  s.text("ops", "**", "one '*' or '/' per input, in port order: \"*/\" is in1/in2",
         checks::all_of({checks::chars_in("*/"), checks::port_count()}))
      .sets_port_count("inputs");
}

Product::Product(const Params& p) {
  for (char op : p.text("ops")) {
    divide_.push_back(op == '/');
    in_.push_back(declare_input("in" + std::to_string(in_.size() + 1), Width::inherited()));
  }
  y_ = declare_output("y", Width::of(in_[0]), Depends::all_inputs());
  declare_partials();
}

void Product::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  std::fill(y.begin(), y.end(), 1.0);
  for (size_t k = 0; k < in_.size(); ++k) {
    auto u = c.in_vec(in_[k]);
    assert(u.size() == y.size() && "Product inputs must have equal widths");
    // Division by zero is left to give inf: the engine reports the non-finite signal.
    if (divide_[k])
      for (size_t i = 0; i < y.size(); ++i) y[i] /= u[i];
    else
      for (size_t i = 0; i < y.size(); ++i) y[i] *= u[i];
  }
}

std::string Product::check_widths(std::span<const int> widths) const {
  return equal_widths(inputs(), widths);
}

void Product::partials(const Context& c, const Partials& p) const {
  const size_t n = c.out_vec(y_).size();
  for (size_t k = 0; k < in_.size(); ++k)
    for (size_t i = 0; i < n; ++i) {
      // d/dx of x (or 1/x) times the other factors: 1 (or -1/x^2) times their product.
      const double uk = c.in_vec(in_[k])[i];
      double d = divide_[k] ? -1.0 / (uk * uk) : 1.0;
      for (size_t m = 0; m < in_.size(); ++m) {
        if (m == k) continue;
        const double um = c.in_vec(in_[m])[i];
        d = divide_[m] ? d / um : d * um;
      }
      p.dy_du(y_, in_[k], static_cast<int>(i), static_cast<int>(i)) = d;
    }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Product, "Product", "math",
                        "y = product of the inputs; `ops` \"*/\" gives in1/in2")
