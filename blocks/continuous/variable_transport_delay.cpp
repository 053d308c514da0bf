#include "blocks/continuous/variable_transport_delay.h"

#include <algorithm>

#include "framework/registry.h"

namespace blocksim::blocks {

void VariableTransportDelay::declare_params(ParamSchema& s) {
  s.scalar("max_delay", "s", "1", "longest delay kept; tau is clamped to [0, max_delay]", checks::positive());
  declare_delay_history_params(s);
}

VariableTransportDelay::VariableTransportDelay(const Params& p)
    : max_delay_(p.scalar("max_delay")), y0_(p.scalar("y0")) {
  u_ = declare_input("u", Width::inherited());
  tau_ = declare_input("tau", 1, "s");
  y_ = declare_output("y", Width::of(u_), Depends::on({tau_}));
  past_ = declare_history(u_, max_delay_, 0.0, p.integer("buffer_limit"));
  declare_partials();
}

void VariableTransportDelay::outputs(const Context& c) const {
  const double d = std::clamp(c.in(tau_), 0.0, max_delay_);
  const double at = c.time() - d;
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < y.size(); ++i) y[i] = delayed(past_, at, y0_, static_cast<int>(i));
}

void VariableTransportDelay::partials(const Context& c, const Partials& p) const {
  const double tau = c.in(tau_);
  if (!(tau > 0 && tau < max_delay_)) return;  // clamped: y does not move with tau
  const double at = c.time() - tau;
  for (int i = 0, n = static_cast<int>(c.out_vec(y_).size()); i < n; ++i)
    p.dy_du(y_, tau_, i, 0) = -delayed_slope(past_, at, i);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::VariableTransportDelay, "VariableTransportDelay", "continuous",
                        "y(t) = u(t - clamp(tau(t), 0, max_delay)), y0 before the start")
