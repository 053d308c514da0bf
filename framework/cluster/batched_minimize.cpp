#include "framework/cluster/batched_minimize.h"

#include <algorithm>
#include <map>

#include "framework/interrupt.h"

namespace blocksim::cluster {

namespace {

struct BatchFull {};  // thrown through minimize(), which rethrows what its objective throws

}  // namespace

TuneResult minimize_in_batches(const std::vector<TunedParameter>& parameters, const BatchObjective& objective,
                               const TunerOptions& options, size_t batch_size, BatchStats* stats) {
  BatchStats local;
  BatchStats& count = stats ? *stats : local;
  if (batch_size <= 1) {
    TunerObjective one = [&](const std::vector<double>& x) {
      throw_if_interrupted("tuning interrupted");
      ++count.evaluated;
      auto value = objective({x}).front();
      throw_if_interrupted("tuning interrupted");  // its runs were cut short: not a value
      return value;
    };
    ++count.passes;
    return minimize(parameters, one, options);
  }
  std::map<std::vector<double>, std::pair<double, bool>> known;
  int reported = 0;  // evaluations passed to options.progress
  for (;;) {
    std::vector<std::vector<double>> unknown;
    bool speculating = false;
    std::pair<double, bool> guess{1.0, true};
    TunerOptions pass = options;
    pass.progress = [&](const TunerProgress& p) {
      if (speculating || p.evaluation <= reported) return;
      reported = p.evaluation;
      if (options.progress) options.progress(p);
    };
    TunerObjective answer = [&](const std::vector<double>& x) {
      if (auto it = known.find(x); it != known.end()) {
        if (!speculating) guess = it->second;
        return it->second;
      }
      throw_if_interrupted("tuning interrupted");  // known points replay; a new one is not evaluated
      speculating = true;
      // NLopt may ask for more points after the stop (DIRECT ends its iteration first).
      if (unknown.size() >= batch_size) throw BatchFull{};
      if (std::find(unknown.begin(), unknown.end(), x) == unknown.end()) unknown.push_back(x);
      if (unknown.size() >= batch_size) throw BatchFull{};
      return guess;
    };
    ++count.passes;
    try {
      TuneResult result = minimize(parameters, answer, pass);
      if (unknown.empty()) return result;
    } catch (const BatchFull&) {
    }
    std::vector<std::pair<double, bool>> values = objective(unknown);
    if (interrupt_requested()) continue;  // cut short: the next pass replays what is known and stops
    count.evaluated += static_cast<int>(unknown.size());
    for (size_t k = 0; k < unknown.size(); ++k) known.emplace(unknown[k], values[k]);
  }
}

}  // namespace blocksim::cluster
