#include "blocks/math/gain.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Gain::declare_params(ParamSchema& s) { s.scalar("K", "-", "1", "gain"); }

Gain::Gain(const Params& p) : k_(p.scalar("K")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
}

void Gain::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = k_ * u[i];
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Gain, "Gain", "math", "y = K*u, elementwise")
