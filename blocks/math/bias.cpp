#include "blocks/math/bias.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void Bias::declare_params(ParamSchema& s) { s.scalar("bias", "-", "0", "added to every element"); }

Bias::Bias(const Params& p) : bias_(p.scalar("bias")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  declare_partials();
}

void Bias::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = u[i] + bias_;
}

void Bias::partials(const Context& c, const Partials& p) const {
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i) p.dy_du(y_, u_, i, i) = 1.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Bias, "Bias", "math", "y = u + bias, elementwise")
