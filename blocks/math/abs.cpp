#include "blocks/math/abs.h"

#include <cmath>

#include "framework/registry.h"

namespace blocksim::blocks {

Abs::Abs(const Params&) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
}

void Abs::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = std::abs(u[i]);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Abs, "Abs", "math", "y = |u|, elementwise")
