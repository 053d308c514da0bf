#include "blocks/discrete/unit_delay.h"

#include <algorithm>

#include "blocks/discrete/sample_time_params.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void UnitDelay::declare_params(ParamSchema& s) {
  s.scalar("x0", "-", "0", "output until the first update, every element");
  declare_sample_time_params(s);
}

UnitDelay::UnitDelay(const Params& p) {
  declare_sample_time(sample_time_from(p));
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::none());
  x_ = declare_discrete_state("x", p.scalar("x0"), Width::of(u_));
}

void UnitDelay::outputs(const Context& c) const {
  auto x = c.xd_vec(x_);
  std::copy(x.begin(), x.end(), c.out_vec(y_).begin());
}

void UnitDelay::update(const Context& c) const {
  auto u = c.in_vec(u_);
  std::copy(u.begin(), u.end(), c.xd_next(x_).begin());
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::UnitDelay, "UnitDelay", "discrete",
                        "y[k] = u[k-1] (z^-1), y[0] = x0")
