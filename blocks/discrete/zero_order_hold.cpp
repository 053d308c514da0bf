#include "blocks/discrete/zero_order_hold.h"

#include <algorithm>

#include "blocks/discrete/sample_time_params.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void ZeroOrderHold::declare_params(ParamSchema& s) { declare_sample_time_params(s); }

ZeroOrderHold::ZeroOrderHold(const Params& p) {
  declare_sample_time(sample_time_from(p), InputRates::Any);
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
}

void ZeroOrderHold::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  std::copy(u.begin(), u.end(), c.out_vec(y_).begin());
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::ZeroOrderHold, "ZeroOrderHold", "discrete",
                        "y[k] = u(t_k), held until the next hit; samples any rate")
BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::RateTransition, "RateTransition", "discrete",
                        "explicit rate transition: the input sampled (or held) at this block's Ts")
