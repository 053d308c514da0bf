#include "blocks/continuous/transport_delay.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void TransportDelay::declare_params(ParamSchema& s) {
  s.scalar("delay", "s", "1", "dead time tau, > 0", checks::positive());
  declare_delay_history_params(s);
}

TransportDelay::TransportDelay(const Params& p) : tau_(p.scalar("delay")), y0_(p.scalar("y0")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::none());
  past_ = declare_history(u_, tau_, tau_, p.integer("buffer_limit"));
  declare_partials();
}

void TransportDelay::outputs(const Context& c) const {
  auto y = c.out_vec(y_);
  const double at = c.time() - tau_;
  for (size_t i = 0; i < y.size(); ++i) y[i] = delayed(past_, at, y0_, static_cast<int>(i));
}

void TransportDelay::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  append_delay_breaking_points(t0, tau_, t_end, times);
}

void TransportDelay::partials(const Context&, const Partials&) const {}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::TransportDelay, "TransportDelay", "continuous",
                        "y(t) = u(t - delay), y0 before t0 + delay (history from the solver's dense output)")
