#include "blocks/sources/sine.h"

#include <cmath>
#include <numbers>

#include "framework/registry.h"

namespace blocksim::blocks {

void Sine::declare_params(ParamSchema& s) {
  s.scalar("amplitude", "-", "1", "peak deviation from `bias`")
      .scalar("frequency", "Hz", "1", "frequency in cycles per second", checks::nonnegative())
      .scalar("phase", "rad", "0", "phase at t = 0")
      .scalar("bias", "-", "0", "offset added to the wave");
}

Sine::Sine(const Params& p)
    : amplitude_(p.scalar("amplitude")),
      omega_(2 * std::numbers::pi * p.scalar("frequency")),
      phase_(p.scalar("phase")),
      bias_(p.scalar("bias")) {
  y_ = declare_output("y", 1, Depends::none());
  dy_ = declare_output("dy", 1, Depends::none());
}

void Sine::outputs(const Context& c) const {
  double theta = omega_ * c.time() + phase_;
  c.out(y_) = bias_ + amplitude_ * std::sin(theta);
  c.out(dy_) = omega_ * amplitude_ * std::cos(theta);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Sine, "Sine", "sources",
                        "y = bias + amplitude*sin(2*pi*frequency*t + phase), dy = dy/dt")
