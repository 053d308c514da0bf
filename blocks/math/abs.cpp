#include "blocks/math/abs.h"

#include <algorithm>

#include "framework/registry.h"

namespace blocksim::blocks {

Abs::Abs(const Params&) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  zero_ = declare_zero_crossing("zero", Width::of(u_));
  sign_ = declare_mode("sign", 1, Width::of(u_));
  declare_partials();
}

void Abs::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = c.mode(sign_, static_cast<int>(i)) * u[i];
}

void Abs::zero_crossings(const Context& c) const {
  auto u = c.in_vec(u_);
  std::copy(u.begin(), u.end(), c.zc_vec(zero_).begin());
}

void Abs::update_modes(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int e = static_cast<int>(i);
    const int crossed = c.crossed(zero_, e);
    c.set_mode(sign_, crossed != 0 ? crossed : u[i] > 0 ? 1 : u[i] < 0 ? -1 : c.mode(sign_, e), e);
  }
}

void Abs::partials(const Context& c, const Partials& p) const {
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i) p.dy_du(y_, u_, i, i) = c.mode(sign_, i);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Abs, "Abs", "math", "y = |u|, elementwise")
