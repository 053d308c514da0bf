#include "blocks/math/sign.h"

#include "framework/registry.h"

namespace blocksim::blocks {

Sign::Sign(const Params&) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
}

void Sign::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = (u[i] > 0) - (u[i] < 0);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Sign, "Sign", "math",
                        "y = sign(u) in {-1, 0, 1}, elementwise")
