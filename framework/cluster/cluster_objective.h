// A tuning objective over the ranks of an MPI job: the experiments of a batch of
// points, one work item per (point, experiment), computed on every rank's threads
// (WorkPool) and combined on rank 0 by ExperimentObjective::combine, so a score is
// the same bits as ExperimentObjective::evaluate gives in one process.
#pragma once

#include <vector>

#include "framework/cluster/session.h"
#include "framework/cluster/work_pool.h"
#include "framework/studies/objective.h"

namespace blocksim::cluster {

class ClusterObjective {
 public:
  // Collective: every rank constructs it over the same objective.
  ClusterObjective(const Session& session, const ExperimentObjective& objective, int jobs);

  // Rank 0: the score of every point.
  std::vector<Score> evaluate(const std::vector<std::vector<double>>& points);
  // Points per batch that keep every thread of the job busy (at least 1).
  size_t batch_points() const;
  void finish() { pool_.finish(); }  // rank 0: the other ranks leave serve()
  void serve() { pool_.serve(); }    // other ranks
  int total_threads() const { return pool_.total_threads(); }

 private:
  WorkPool::Compute prepare(const std::string& payload) const;
  const ExperimentObjective& objective_;
  WorkPool pool_;
};

}  // namespace blocksim::cluster
