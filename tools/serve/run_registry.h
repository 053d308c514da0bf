// The editor's runs: each in a thread of its own, at most `max_active` at once,
// streaming through a RunChannel and ending with the summary `blocksim run --json`
// writes (tools/cli/run_support.h), the metrics `--metrics` adds and the lines the
// command prints. Finished runs are kept for a while so late readers see them.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "framework/studies/runner.h"
#include "tools/serve/run_channel.h"

namespace blocksim::serve {

struct MetricChoice {
  std::string set;  // "" for none, else "step" or "tracking"
  std::string signal = "x", reference = "x_ref";
};

class RunRegistry {
 public:
  explicit RunRegistry(int max_active) : max_active_(max_active) {}
  ~RunRegistry();  // asks every run to stop and waits for them
  RunRegistry(const RunRegistry&) = delete;
  RunRegistry& operator=(const RunRegistry&) = delete;

  // The new run's id, or nullopt when `max_active` runs are under way.
  std::optional<int> start(RunRequest request, MetricChoice metrics);
  std::shared_ptr<RunChannel> find(int id) const;
  // Asks every run under way to stop (the server does before it stops, so that no
  // event stream keeps one of its threads).
  void stop_all();

 private:
  struct Entry {
    std::shared_ptr<RunChannel> channel;
    std::thread thread;
  };
  static void execute(RunRequest request, const MetricChoice& metrics, RunChannel& channel);
  void forget_old_runs();  // with the lock held

  static constexpr size_t kKeptRuns = 8;
  const int max_active_;
  mutable std::mutex mutex_;
  std::map<int, Entry> runs_;
  int next_id_ = 1;
};

}  // namespace blocksim::serve
