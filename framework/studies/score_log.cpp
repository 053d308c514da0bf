#include "framework/studies/score_log.h"

namespace blocksim {

std::pair<double, bool> ScoreLog::evaluate(const std::vector<double>& x) {
  last_ = objective_.evaluate(x);
  if (++calls_ == 1) start_ = best_ = last_;
  if (last_.feasible && (!best_.feasible || last_.total < best_.total)) best_ = last_;
  return {last_.total, last_.feasible};
}

}  // namespace blocksim
