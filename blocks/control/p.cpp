#include "blocks/control/p.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void P::declare_params(ParamSchema& s) {
  s.scalar("Kp", "-", std::nullopt, "proportional gain, in units of y per unit of u");
}

P::P(const Params& p) : kp_(p.scalar("Kp")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
}

void P::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = kp_ * u[i];
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::P, "P", "control", "y = Kp*u, a proportional controller")
