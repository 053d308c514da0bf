#include "blocks/discontinuities/saturation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Saturation::declare_params(ParamSchema& s) {
  s.scalar("lower", "-", "-1", "lower limit (-inf: none)")
      .allow_infinite()
      .scalar("upper", "-", "1", "upper limit (inf: none)")
      .allow_infinite();
}

Saturation::Saturation(const Params& p) : lower_(p.scalar("lower")), upper_(p.scalar("upper")) {
  if (lower_ > upper_) {
    std::ostringstream m;
    m << "parameter 'lower' (" << lower_ << ") is above 'upper' (" << upper_ << "); swap them";
    throw ParamError("lower", m.str());
  }
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  lower_zc_ = declare_zero_crossing("lower", Width::of(u_));
  upper_zc_ = declare_zero_crossing("upper", Width::of(u_));
  region_ = declare_mode("region", 0, Width::of(u_));
  declare_partials();
}

void Saturation::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int m = c.mode(region_, static_cast<int>(i));
    y[i] = m > 0 ? upper_ : m < 0 ? lower_ : u[i];
  }
}

void Saturation::zero_crossings(const Context& c) const {
  auto u = c.in_vec(u_);
  auto gl = c.zc_vec(lower_zc_);
  auto gu = c.zc_vec(upper_zc_);
  // An infinite limit is never crossed: a constant keeps the solver's search finite.
  for (size_t i = 0; i < u.size(); ++i) {
    gl[i] = std::isinf(lower_) ? 1.0 : u[i] - lower_;
    gu[i] = std::isinf(upper_) ? -1.0 : u[i] - upper_;
  }
}

void Saturation::update_modes(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int e = static_cast<int>(i);
    // At a located crossing u sits on the limit: its direction says which side it goes to.
    const int up = c.crossed(upper_zc_, e), down = c.crossed(lower_zc_, e);
    int m = u[i] > upper_ ? 1 : u[i] < lower_ ? -1 : 0;
    if (up > 0) m = 1;
    else if (down < 0) m = -1;
    else if (up < 0 || down > 0) m = 0;
    else if (u[i] == upper_ && u[i] > lower_) m = c.mode(region_, e) > 0 ? 1 : 0;
    else if (u[i] == lower_ && u[i] < upper_) m = c.mode(region_, e) < 0 ? -1 : 0;
    c.set_mode(region_, m, e);
  }
}

void Saturation::partials(const Context& c, const Partials& p) const {
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i)
    p.dy_du(y_, u_, i, i) = c.mode(region_, i) == 0 ? 1.0 : 0.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Saturation, "Saturation", "discontinuities",
                        "y = clamp(u, lower, upper), elementwise")
