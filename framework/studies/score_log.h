// The scores a sequential tuning run keeps besides the tuner's numbers: the last
// evaluation's (for progress), the start point's and the best feasible point's, so a
// report can say per experiment how the tuning changed it. The embedding API
// (framework/embed/studies.h) wraps its objective with it; `blocksim tune`, whose
// evaluations come in batches over MPI ranks, keeps them by point instead
// (tools/cli/tune_command.cpp).
#pragma once

#include <utility>
#include <vector>

#include "framework/studies/objective.h"

namespace blocksim {

class ScoreLog {
 public:
  explicit ScoreLog(const ExperimentObjective& objective) : objective_(objective) {}
  // The tuner's objective: evaluates x, keeps its score, returns (total, feasible).
  std::pair<double, bool> evaluate(const std::vector<double>& x);
  const Score& last() const { return last_; }
  const Score& start() const { return start_; }  // the first evaluation's
  const Score& best() const { return best_; }    // the lowest feasible total so far

 private:
  const ExperimentObjective& objective_;
  Score last_, start_, best_;
  int calls_ = 0;
};

}  // namespace blocksim
