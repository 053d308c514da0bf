#include "blocks/routing/selector.h"

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Selector::declare_params(ParamSchema& s) {
  s.vector("indices", "-", "1", "one-based indices of the elements to pass, in output order", checks::not_empty());
}

Selector::Selector(const Params& p) {
  for (double v : p.vector("indices")) {
    if (v < 1 || v != std::round(v))
      throw ParamError("indices", "parameter 'indices' must hold whole numbers >= 1 (one-based), got " +
                                      std::to_string(v));
    indices_.push_back(static_cast<int>(v) - 1);
  }
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", static_cast<int>(indices_.size()), Depends::on({u_}));
  declare_partials();
}

std::string Selector::check_widths(std::span<const int> w) const {
  const int top = *std::max_element(indices_.begin(), indices_.end()) + 1;
  if (top <= w[0]) return "";
  return "parameter 'indices' selects element " + std::to_string(top) + " of input 'u', which has width " +
         std::to_string(w[0]);
}

void Selector::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t k = 0; k < indices_.size(); ++k) y[k] = u[static_cast<size_t>(indices_[k])];
}

void Selector::partials(const Context&, const Partials& p) const {
  for (size_t k = 0; k < indices_.size(); ++k) p.dy_du(y_, u_, static_cast<int>(k), indices_[k]) = 1.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Selector, "Selector", "routing", "y[k] = u[indices[k]] (one-based)")
