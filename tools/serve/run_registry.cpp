#include "tools/serve/run_registry.h"

#include <algorithm>
#include <sstream>

#include "framework/error.h"
#include "tools/cli/exit_codes.h"
#include "tools/cli/run_support.h"

namespace blocksim::serve {

RunRegistry::~RunRegistry() {
  stop_all();
  std::lock_guard lock(mutex_);
  for (auto& [id, entry] : runs_)
    if (entry.thread.joinable()) entry.thread.join();
}

std::optional<int> RunRegistry::start(RunRequest request, MetricChoice metrics) {
  std::lock_guard lock(mutex_);
  forget_old_runs();
  int active = 0;
  for (const auto& [id, entry] : runs_) active += entry.channel->finished() ? 0 : 1;
  if (active >= max_active_) return std::nullopt;
  const int id = next_id_++;
  auto channel = std::make_shared<RunChannel>();
  runs_[id] = {channel, std::thread([request = std::move(request), metrics, channel]() mutable {
                 execute(std::move(request), metrics, *channel);
               })};
  return id;
}

void RunRegistry::stop_all() {
  std::lock_guard lock(mutex_);
  for (auto& [id, entry] : runs_) entry.channel->request_stop();
}

std::shared_ptr<RunChannel> RunRegistry::find(int id) const {
  std::lock_guard lock(mutex_);
  auto it = runs_.find(id);
  return it == runs_.end() ? nullptr : it->second.channel;
}

void RunRegistry::forget_old_runs() {
  while (runs_.size() >= kKeptRuns) {
    auto oldest = std::find_if(runs_.begin(), runs_.end(), [](const auto& r) { return r.second.channel->finished(); });
    if (oldest == runs_.end()) return;
    if (oldest->second.thread.joinable()) oldest->second.thread.join();
    runs_.erase(oldest);
  }
}

void RunRegistry::execute(RunRequest request, const MetricChoice& metrics, RunChannel& channel) {
  request.on_start = [&](const std::vector<std::string>& columns, const std::vector<std::string>& units) {
    channel.start(columns, units);
  };
  request.on_row = [&](std::span<const double> row) { return channel.add_row(row); };
  try {
    RunOutcome outcome = run_diagram(request);
    nlohmann::json summary = cli::summary_json(outcome), figures;
    if (!metrics.set.empty() && !outcome.result.failure && outcome.result.rows() > 0) {
      try {
        figures = cli::metrics_json(outcome.result, {metrics.set, metrics.signal, metrics.reference, {}, {}});
        summary["metrics"] = figures;
      } catch (const InputError& e) {
        summary["metrics_error"] = e.what();
      }
    }
    std::ostringstream text;
    cli::print_summary(text, outcome, "(the editor keeps the rows)", figures);
    channel.finish({{"summary", summary}, {"text", text.str()}});
  } catch (const InputError& e) {
    channel.finish({{"error", {{"message", e.what()}, {"exit_code", cli::kExitBadInput}}}});
  } catch (const SolverError& e) {
    channel.finish({{"error", {{"message", e.what()}, {"exit_code", cli::kExitSolverFailure}}}});
  } catch (const std::exception& e) {
    channel.finish({{"error", {{"message", e.what()}, {"exit_code", cli::kExitIoFailure}}}});
  }
}

}  // namespace blocksim::serve
