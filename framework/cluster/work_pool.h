// Items computed on every rank's threads, handed out by rank 0 in chunks.
//
// Work comes in rounds (a sweep is one round; a tune has one per batch of points).
// Every rank can compute item i of a round from the round's payload, so only item
// numbers travel out and serialised results travel back. Rank 0 coordinates from
// its main thread and also computes on its own threads; each other rank's main
// thread runs the chunks it is given on its threads (`jobs`) and asks for more.
//
// Hand-out is dynamic, because runs differ in cost (10x in a robustness sweep):
// a rank gets a chunk when it returns one, and holds two at a time, so it never waits
// for rank 0's answer. A chunk is guided (a share of what remains, shrinking towards
// the end so the last chunks balance) and capped at about half a second of work (from
// the mean cost measured so far), which keeps rank 0 at a few messages per rank and
// second, and bounds what a killed rank loses.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "framework/cluster/session.h"

namespace blocksim::cluster {

struct PoolStats {
  size_t chunks = 0;         // sent to other ranks
  size_t remote_items = 0;   // computed on other ranks
  size_t local_items = 0;    // computed on rank 0's threads
};

class WorkPool {
 public:
  // A round's item -> its result, called from any thread of any rank; must not throw.
  using Compute = std::function<std::string(size_t item)>;
  // Rank 0: a finished item's result, one call at a time, in no particular order.
  using Absorb = std::function<void(size_t item, const std::string& result)>;
  // Every rank: the compute function of a round, from its payload.
  using Prepare = std::function<Compute(const std::string& payload)>;

  // Collective: every rank constructs its pool. `jobs` threads per rank (0: one per
  // core); rank 0 computes on `root_jobs` of its own (0: coordinates only, which a
  // job of one rank cannot do, so it then computes on `jobs`).
  WorkPool(const Session& session, int jobs, Prepare prepare, int root_jobs);

  // Rank 0: computes every item of `items` once across the ranks. An error during
  // the round ends the whole job (Session::guard); one before or after it leaves the
  // other ranks waiting for the next round, so the caller ends them with finish().
  void run_round(const std::string& payload, const std::vector<size_t>& items, const Absorb& absorb);
  // Rank 0: ends serve() on the other ranks.
  void finish();
  // Other ranks: compute what rank 0 hands out until it calls finish().
  void serve();

  // Rank 0: at most this many items per chunk (default: no limit but the time cap);
  // for measuring rank 0's cost per message.
  void set_chunk_limit(size_t items) { chunk_limit_ = items; }

  // Threads that compute, over all ranks (known on rank 0).
  int total_threads() const;
  const PoolStats& stats() const { return stats_; }

 private:
  struct Round;
  void coordinate(Round& round);
  void serve_rounds();
  std::string run_chunk(const Compute& compute, const std::vector<size_t>& items) const;

  const Session& session_;
  int jobs_, root_jobs_;
  Prepare prepare_;
  std::vector<int> threads_of_rank_;
  PoolStats stats_;
  size_t chunk_limit_ = 0;
};

}  // namespace blocksim::cluster
