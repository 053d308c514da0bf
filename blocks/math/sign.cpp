#include "blocks/math/sign.h"

#include <algorithm>

#include "framework/registry.h"

namespace blocksim::blocks {

Sign::Sign(const Params&) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  zero_ = declare_zero_crossing("zero", Width::of(u_));
  sign_ = declare_mode("sign", 0, Width::of(u_));
  declare_partials();
}

void Sign::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < y.size(); ++i) y[i] = c.mode(sign_, static_cast<int>(i));
}

void Sign::zero_crossings(const Context& c) const {
  auto u = c.in_vec(u_);
  std::copy(u.begin(), u.end(), c.zc_vec(zero_).begin());
}

void Sign::update_modes(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int e = static_cast<int>(i);
    const int crossed = c.crossed(zero_, e);
    // At a located crossing u is zero up to rounding: the new side is the direction.
    c.set_mode(sign_, crossed != 0 ? crossed : (u[i] > 0) - (u[i] < 0), e);
  }
}

void Sign::partials(const Context&, const Partials&) const {}  // all zero: see the header

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Sign, "Sign", "math",
                        "y = sign(u) in {-1, 0, 1}, elementwise")
