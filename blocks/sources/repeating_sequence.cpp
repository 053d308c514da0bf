#include "blocks/sources/repeating_sequence.h"

#include <cmath>

#include "blocks/sources/periodic.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void RepeatingSequence::declare_params(ParamSchema& s) {
  s.vector("times", "s", "0, 1", "times of the points in one period, from 0; the last is the period")
      .vector("values", "-", "0, 1", "value at each time");
}

RepeatingSequence::RepeatingSequence(const Params& p) {
  const std::vector<double>& t = p.vector("times");
  if (p.vector("values").size() != t.size())
    throw ParamError("values", "parameter 'values' has " + std::to_string(p.vector("values").size()) +
                                   " elements for " + std::to_string(t.size()) + " times");
  if (t.empty() || t.front() != 0)
    throw ParamError("times", "parameter 'times' must start at 0 (one period from 0 to its last time)");
  wave_ = std::make_unique<TimeSeries>(t, std::vector<std::vector<double>>{p.vector("values")}, Interpolation::Linear, "times");
  period_ = wave_->last_time();
  if (!(period_ > 0)) throw ParamError("times", "parameter 'times' must end after 0: its last time is the period");
  y_ = declare_output("y", 1, Depends::none());
}

void RepeatingSequence::outputs(const Context& c) const {
  c.out(y_) = wave_->value(0, cycle_fraction(c.time(), 0.0, period_) * period_);
}

void RepeatingSequence::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  std::vector<double> in_period;
  wave_->breaks(0.0, period_, in_period);
  std::vector<double> fractions;
  for (double b : in_period)
    if (b < period_) fractions.push_back(b / period_);
  cycle_edges(0.0, period_, fractions, t0, t_end, times);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::RepeatingSequence, "RepeatingSequence", "sources",
                        "points (t, y) over one period, linearly interpolated and repeated")
