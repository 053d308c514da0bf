#include "blocks/control/p.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void P::declare_params(ParamSchema& s) {
  s.scalar("Kp", "-", std::nullopt, "proportional gain, in units of y per unit of u");
}

P::P(const Params& p) : kp_(p.scalar("Kp")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  declare_partials();
}

void P::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = kp_ * u[i];
}

void P::partials(const Context& c, const Partials& p) const {
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i) p.dy_du(y_, u_, i, i) = kp_;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::P, "P", "control", "y = Kp*u, a proportional controller")
