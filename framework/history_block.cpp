#include "framework/history_block.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace blocksim {

void declare_delay_history_params(ParamSchema& s, std::string y0_unit) {
  s.scalar("y0", std::move(y0_unit), "0",
           "the delayed input's value before the start (the output reads it while t - delay < t0), every element")
      .integer("buffer_limit", "0", "the most history samples kept (0: no limit); more fails the run",
               checks::nonnegative());
}

void append_delay_breaking_points(double t0, double tau, double t_end, std::vector<double>& times) {
  for (int k = 1; k <= kDelayBreakingPoints && t0 + k * tau <= t_end; ++k) times.push_back(t0 + k * tau);
}

History HistoryBlock::declare_history(InputPort u, double max_delay, double min_delay, long max_samples) {
  if (u.index < 0) throw std::logic_error("declare_history: an undeclared input");
  if (!(min_delay >= 0 && max_delay >= min_delay && std::isfinite(max_delay)))
    throw std::logic_error("declare_history: delays need 0 <= min_delay <= max_delay < inf");
  decls_.push_back({u.index, false, max_delay, min_delay, max_samples});
  return History{static_cast<int>(decls_.size()) - 1};
}

History HistoryBlock::declare_history(OutputPort y, long max_samples) {
  if (y.index < 0) throw std::logic_error("declare_history: an undeclared output");
  decls_.push_back({y.index, true, 0.0, 0.0, max_samples});
  return History{static_cast<int>(decls_.size()) - 1};
}

double HistoryBlock::delayed(History h, double at, double before, int i) const {
  const int k = first_ + h.index;
  if (store_ == nullptr || store_->before_start(k, at)) return before;
  return store_->value_at(k, i, at);
}

double HistoryBlock::delayed_slope(History h, double at, int i) const {
  const int k = first_ + h.index;
  if (store_ == nullptr || store_->before_start(k, at)) return 0.0;
  return store_->slope_at(k, i, at);
}

double HistoryBlock::previous_step(const Context& c, History h, double before, int i) const {
  double value = before;
  if (store_ != nullptr) store_->previous_step(first_ + h.index, i, c.time(), value);
  return value;
}

}  // namespace blocksim
