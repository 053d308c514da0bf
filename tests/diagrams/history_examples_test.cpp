// The example diagrams of the history blocks (diagrams/examples/smith_predictor.xml,
// delays_memory_backlash.xml) against their closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/studies/runner.h"

namespace blocksim {
namespace history_examples_test {

RunOutcome run_example(const std::string& diagram, std::vector<std::pair<std::string, std::string>> sets = {}) {
  RunRequest r;
  r.diagram = BLOCKSIM_SOURCE_DIR "/diagrams/examples/" + diagram;
  r.load.overrides = std::move(sets);
  return run_diagram(r);
}

// With a perfect model the Smith predictor gives the loop without dead time, delayed:
// x = 1 - exp(-wc (t - 0.5 - theta)) after the step at 0.5 (wc = 4), 0 before.
TEST(SmithPredictorExample, IsTheUndelayedLoopDelayedByTheDeadTime) {
  for (const char* theta : {"0.4", "1.1"}) {
    RunOutcome o = run_example("smith_predictor.xml", {{"theta", theta}});
    ASSERT_FALSE(o.result.failure) << *o.result.failure;
    const double dead = std::stod(theta);
    const auto t = o.result.column("time"), x = o.result.column("x");
    for (size_t k = 0; k < t.size(); ++k) {
      const double s = t[k] - 0.5 - dead;
      EXPECT_NEAR(x[k], s <= 0 ? 0.0 : 1 - std::exp(-4 * s), 2e-6) << "theta " << theta << ", t = " << t[k];
    }
  }
}

TEST(DelaysMemoryBacklashExample, EachBlockDoesWhatItsCommentSays) {
  RunOutcome o = run_example("delays_memory_backlash.xml");
  ASSERT_FALSE(o.result.failure) << *o.result.failure;
  const auto t = o.result.column("time"), delayed = o.result.column("u_delayed");
  const auto previous = o.result.column("u_previous"), driven = o.result.column("driven_position");
  const double w = 2 * M_PI * 0.25;
  for (size_t k = 0; k < t.size(); ++k) {
    const double at = t[k] - (0.5 + 0.25 * std::sin(t[k]));
    EXPECT_NEAR(delayed[k], at < 0 ? 0.0 : std::sin(w * at), 1e-6) << "t = " << t[k];
    // One step (at most max_step = 0.05 s) behind the drive.
    if (t[k] > 0) {
      EXPECT_LE(std::abs(previous[k] - std::sin(w * t[k])), w * 0.05 + 1e-9) << "t = " << t[k];
    }
    EXPECT_LE(std::abs(driven[k]), 0.8 + 1e-9);
  }
}

}  // namespace
}  // namespace blocksim
