// A sweep over the ranks of an MPI job (or the threads of one process), journalled
// and resumable: rank 0 hands the planned runs out (WorkPool), journals every row it
// receives, and writes the CSV once, in plan order, with write_sweep_csv, so the file
// is byte for byte the one `run_sweep` gives on one machine. Every rank plans the
// sweep itself from the same spec; only run numbers and rows travel.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "framework/cluster/session.h"
#include "framework/studies/sweep.h"

namespace blocksim::cluster {

struct ClusterSweepOptions {
  std::string csv;       // the results, written by rank 0 when every run is done
  std::string journal;   // removed once the CSV is written
  std::string identity;  // journal_identity() of everything that decides the rows
  bool resume = false;   // continue the journal instead of starting over
  int root_jobs = -1;    // rank 0's computing threads; -1: as spec.jobs, 0: coordinate only
};

struct ClusterSweepResult {
  std::vector<SweepRow> rows;  // rank 0: every row in plan order; other ranks: none
  size_t resumed = 0;          // rows taken from the journal
  bool torn_tail = false;      // the journal ended in a torn line (cut off)
  int ranks = 1;
  int threads = 1;             // computing threads over all ranks
  int interrupted = 0;         // the signal of a stop request (framework/interrupt.h); the journal is kept
};

// What decides a sweep's rows, for its journal's header: the diagram file's bytes,
// the overrides applied to every run, the plan (every run's values), the metrics and
// the simulation settings. A journal of any other sweep is refused on --resume.
std::string sweep_identity(const DiagramTemplate& diagram, const SweepSpec& spec, const Overrides& base);

// Collective: every rank calls it. Never throws for a failing run (a row says why);
// InputError for a journal of another sweep, IoError when a file cannot be
// written. `done(finished, total)` is called on rank 0 as rows arrive.
ClusterSweepResult run_cluster_sweep(const Session& session, const DiagramTemplate& diagram, const SweepSpec& spec,
                                     const ClusterSweepOptions& options,
                                     const std::function<void(size_t done, size_t total)>& done = {});

}  // namespace blocksim::cluster
