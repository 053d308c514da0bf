#include "blocks/sources/ramp.h"

#include <algorithm>

#include "framework/registry.h"

namespace blocksim::blocks {

void Ramp::declare_params(ParamSchema& s) {
  s.scalar("slope", "1/s", "1", "rate of rise after `start`, in units of y per second")
      .scalar("start", "s", "0", "time the ramp begins")
      .scalar("initial", "-", "0", "output up to `start`");
}

Ramp::Ramp(const Params& p)
    : slope_(p.scalar("slope")), start_(p.scalar("start")), initial_(p.scalar("initial")) {
  y_ = declare_output("y", 1, Depends::none());
}

void Ramp::outputs(const Context& c) const {
  c.out(y_) = initial_ + slope_ * std::max(0.0, c.time() - start_);
}

void Ramp::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  if (start_ >= t0 && start_ <= t_end) times.push_back(start_);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Ramp, "Ramp", "sources",
                        "y = initial + slope*max(0, t - start)")
