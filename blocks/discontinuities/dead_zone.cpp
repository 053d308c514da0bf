#include "blocks/discontinuities/dead_zone.h"

#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void DeadZone::declare_params(ParamSchema& s) {
  s.scalar("start", "-", "-0.5", "lower edge of the dead band")
      .scalar("end", "-", "0.5", "upper edge of the dead band");
}

DeadZone::DeadZone(const Params& p) : start_(p.scalar("start")), end_(p.scalar("end")) {
  if (start_ > end_) {
    std::ostringstream m;
    m << "parameter 'start' (" << start_ << ") is above 'end' (" << end_ << "); swap them";
    throw ParamError("start", m.str());
  }
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  start_zc_ = declare_zero_crossing("start", Width::of(u_));
  end_zc_ = declare_zero_crossing("end", Width::of(u_));
  region_ = declare_mode("region", 0, Width::of(u_));
  declare_partials();
}

void DeadZone::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int m = c.mode(region_, static_cast<int>(i));
    y[i] = m > 0 ? u[i] - end_ : m < 0 ? u[i] - start_ : 0.0;
  }
}

void DeadZone::zero_crossings(const Context& c) const {
  auto u = c.in_vec(u_);
  auto gs = c.zc_vec(start_zc_);
  auto ge = c.zc_vec(end_zc_);
  for (size_t i = 0; i < u.size(); ++i) gs[i] = u[i] - start_, ge[i] = u[i] - end_;
}

void DeadZone::update_modes(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int e = static_cast<int>(i);
    int m = u[i] > end_ ? 1 : u[i] < start_ ? -1 : 0;
    if (c.crossed(end_zc_, e) > 0) m = 1;
    else if (c.crossed(start_zc_, e) < 0) m = -1;
    else if (c.crossed(end_zc_, e) < 0 || c.crossed(start_zc_, e) > 0) m = 0;
    c.set_mode(region_, m, e);
  }
}

void DeadZone::partials(const Context& c, const Partials& p) const {
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i)
    p.dy_du(y_, u_, i, i) = c.mode(region_, i) != 0 ? 1.0 : 0.0;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::DeadZone, "DeadZone", "discontinuities",
                        "y = 0 in [start, end], else u minus the nearer edge")
