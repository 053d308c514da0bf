#include "blocks/math/gain.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Gain::declare_params(ParamSchema& s) { s.scalar("K", "-", "1", "gain"); }

Gain::Gain(const Params& p) : k_(p.scalar("K")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  declare_partials();
}

void Gain::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = k_ * u[i];
}

void Gain::partials(const Context& c, const Partials& p) const {
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i) p.dy_du(y_, u_, i, i) = k_;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Gain, "Gain", "math", "y = K*u, elementwise")
