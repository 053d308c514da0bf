#include "blocks/discontinuities/rate_limiter.h"

#include <algorithm>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void RateLimiter::declare_params(ParamSchema& s) {
  s.scalar("rising", "1/s", "1", "largest rate of increase (inf: none)", checks::nonnegative())
      .allow_infinite()
      .scalar("falling", "1/s", "-1", "largest rate of decrease, a value <= 0 (-inf: none)")
      .allow_infinite()
      .scalar("tau", "s", "1e-3", "time constant of the tracking lag", checks::positive());
}

RateLimiter::RateLimiter(const Params& p)
    : rising_(p.scalar("rising")), falling_(p.scalar("falling")), tau_(p.scalar("tau")) {
  if (falling_ > 0) {
    std::ostringstream m;
    m << "parameter 'falling' must be <= 0 (it is the most negative slope allowed), got "
      << falling_ << "; write it with a minus sign";
    throw ParamError("falling", m.str());
  }
  u_ = declare_input("u", 1);
  y_ = declare_output("y", 1, Depends::none());
  y_state_ = declare_state("y", 0.0, 1.0);
}

void RateLimiter::outputs(const Context& c) const { c.out(y_) = c.x(y_state_); }

void RateLimiter::derivatives(const Context& c) const {
  c.dx(y_state_) = std::clamp((c.in(u_)-c.x(y_state_)) / tau_, falling_, rising_);
}

void RateLimiter::initialize(const Context& c) const { c.set_x(y_state_, c.in(u_)); }

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::RateLimiter, "RateLimiter", "discontinuities",
                        "dy/dt = clamp((u - y)/tau, falling, rising), y(t0) = u(t0)")
