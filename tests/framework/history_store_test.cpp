// HistoryStore alone (framework/simulation/history_store.h): samples of known
// functions in, interpolated values, slopes, step ends, jumps and pruning out.
#include "framework/simulation/history_store.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/error.h"

namespace blocksim {
namespace history_store_test {

// One accepted step [t0, t1] of f, sampled as the recorder does: t0 + h/3, t0 + 2h/3, t1.
template <class F>
void step(HistoryStore& s, double t0, double t1, F f) {
  for (int k = 1; k <= 3; ++k) {
    const double t = k == 3 ? t1 : t0 + (t1 - t0) * k / 3.0;
    const double v = f(t);
    s.append(0, t, &v, k == 3);
  }
}

HistoryStore one(double max_delay, long max_samples = 0) {
  return HistoryStore({HistoryStore::Spec{"block 'd' (TransportDelay)", 1, max_delay, max_samples}}, 1e-12);
}

TEST(HistoryStore, ACubicIsReproducedWithItsSlopeAndExtrapolated) {
  const auto f = [](double t) { return t * t * t - 2 * t + 1; };
  HistoryStore s = one(10);
  const double v0 = f(0);
  s.append(0, 0, &v0, true);
  step(s, 0, 0.5, f);
  step(s, 0.5, 1.25, f);
  for (double t : {0.0, 0.1, 0.37, 0.5, 0.9, 1.25, 1.6}) {  // 1.6: past the end
    EXPECT_NEAR(s.value_at(0, 0, t), f(t), 1e-12) << t;
    EXPECT_NEAR(s.slope_at(0, 0, t), 3 * t * t - 2, 1e-11) << t;
  }
  EXPECT_TRUE(s.before_start(0, -1e-9));
  EXPECT_FALSE(s.before_start(0, 0));
  double v = 0;
  EXPECT_TRUE(s.previous_step(0, 0, 1.0, v));
  EXPECT_EQ(v, f(0.5));  // the last step end before 1.0, not the interior samples
  EXPECT_FALSE(s.previous_step(0, 0, 0, v));
}

TEST(HistoryStore, AJumpIsTwoSamplesAndTheLaterOneWins) {
  HistoryStore s = one(10);
  const double zero = 0, one_ = 1;
  s.append(0, 0, &zero, true);
  step(s, 0, 1, [](double) { return 0.0; });
  s.append(0, 1, &one_, true);  // the instant at 1: u jumps to 1
  step(s, 1, 2, [](double) { return 1.0; });
  EXPECT_EQ(s.value_at(0, 0, 0.999), 0.0);
  EXPECT_EQ(s.value_at(0, 0, 1.0), 1.0);
  EXPECT_NEAR(s.value_at(0, 0, 1.5), 1.0, 1e-15);
  double v = -1;
  EXPECT_TRUE(s.previous_step(0, 0, 1.2, v));
  EXPECT_EQ(v, 1.0);
}

TEST(HistoryStore, OldSamplesAreDroppedAndTruncationForgetsTheFuture) {
  HistoryStore s = one(0.5);
  const double zero = 0;
  s.append(0, 0, &zero, true);
  for (int k = 0; k < 1000; ++k) step(s, 0.1 * k, 0.1 * (k + 1), [](double t) { return std::sin(t); });
  // 0.5 s of delay and one step more, three samples a step, and the segment's start.
  EXPECT_LE(s.samples(), 3u * 7 + 1);
  EXPECT_NEAR(s.value_at(0, 0, 100 - 0.5), std::sin(99.5), 1e-5);
  s.truncate_after(99.95);
  // The cut step keeps its first sample: linear from the step's start there (the
  // recorder samples a cut step again from the solver's interpolant instead).
  EXPECT_NEAR(s.value_at(0, 0, 99.92), std::sin(99.92), 2e-4);
  EXPECT_EQ(s.value_at(0, 0, 99.9 + 0.1 / 3), std::sin(99.9 + 0.1 / 3));
  EXPECT_LT(s.samples(), 3u * 7 + 1);
}

TEST(HistoryStore, PassingTheBufferLimitNamesTheBlock) {
  HistoryStore s = one(10, 4);
  const double zero = 0;
  s.append(0, 0, &zero, true);
  step(s, 0, 1, [](double) { return 0.0; });
  try {
    step(s, 1, 2, [](double) { return 0.0; });
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("block 'd' (TransportDelay): the history needs more than buffer_limit = 4"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace blocksim
