#include "blocks/sources/piecewise_sine.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void PiecewiseSine::declare_params(ParamSchema& s) {
  s.scalar("amplitude", "-", "1", "peak deviation from `bias`")
      .scalar("bias", "-", "0", "offset added to the wave")
      .vector("frequencies", "Hz", std::nullopt, "frequency of each segment, in order",
              checks::all_of({checks::not_empty(), checks::nonnegative()}))
      .vector("switch_times", "s", "",
              "times the frequency changes: one fewer than frequencies, increasing")
      .scalar("phase", "rad", "0", "phase at t = 0");
}

PiecewiseSine::PiecewiseSine(const Params& p)
    : amplitude_(p.scalar("amplitude")),
      bias_(p.scalar("bias")),
      switch_times_(p.vector("switch_times")) {
  const auto& f = p.vector("frequencies");
  if (switch_times_.size() + 1 != f.size())
    throw ParamError("switch_times", "parameter 'switch_times' needs " +
                                         std::to_string(f.size() - 1) +
                                         " entries (one fewer than 'frequencies'), got " +
                                         std::to_string(switch_times_.size()));
  for (size_t i = 1; i < switch_times_.size(); ++i)
    if (!(switch_times_[i] > switch_times_[i - 1]))
      throw ParamError("switch_times",
                       "parameter 'switch_times' must be strictly increasing; entry " +
                           std::to_string(i + 1) + " is not after entry " + std::to_string(i));
  for (double fi : f) omega_.push_back(2 * std::numbers::pi * fi);
  // Segment 0 is anchored at t = 0 (where theta = phase), even if the first switch is
  // earlier; each later segment starts where the previous one left off.
  t_start_.push_back(0.0);
  theta_start_.push_back(p.scalar("phase"));
  for (size_t i = 0; i < switch_times_.size(); ++i) {
    double ts = switch_times_[i];
    theta_start_.push_back(theta_start_[i] + omega_[i] * (ts - t_start_[i]));
    t_start_.push_back(ts);
  }
  y_ = declare_output("y", 1, Depends::none());
  dy_ = declare_output("dy", 1, Depends::none());
}

void PiecewiseSine::outputs(const Context& c) const {
  double t = c.time();
  // A switch time belongs to the segment it starts.
  size_t k =
      std::upper_bound(switch_times_.begin(), switch_times_.end(), t) - switch_times_.begin();
  double theta = theta_start_[k] + omega_[k] * (t - t_start_[k]);
  c.out(y_) = bias_ + amplitude_ * std::sin(theta);
  c.out(dy_) = omega_[k] * amplitude_ * std::cos(theta);
}

void PiecewiseSine::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  for (double ts : switch_times_)
    if (ts >= t0 && ts <= t_end) times.push_back(ts);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::PiecewiseSine, "PiecewiseSine", "sources",
                        "phase-continuous sine whose frequency switches at given times")
