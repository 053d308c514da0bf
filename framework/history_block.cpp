#include "framework/history_block.h"

#include <cmath>
#include <stdexcept>

namespace blocksim {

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
