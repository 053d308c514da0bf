#include "blocks/sources/random_number.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/sources/counter_rng.h"
#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace random_number_test {

std::vector<double> draws(testing::BlockHarness& h, double ts, int n, bool backwards = false) {
  std::vector<double> out(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int k = backwards ? n - 1 - i : i;
    h.compute_outputs(k * ts);
    out[static_cast<size_t>(k)] = h.output("y");
  }
  return out;
}

// Sample k depends on (seed, k) only: any evaluation order gives the same sequence.
TEST(RandomNumber, SequenceDependsOnlyOnSeedAndSampleIndex) {
  testing::BlockHarness a("RandomNumber", {{"seed", "42"}, {"Ts", "0.01"}});
  testing::BlockHarness b("RandomNumber", {{"seed", "42"}, {"Ts", "0.01"}});
  testing::BlockHarness other("RandomNumber", {{"seed", "43"}, {"Ts", "0.01"}});
  const std::vector<double> forward = draws(a, 0.01, 200), backward = draws(b, 0.01, 200, true);
  EXPECT_EQ(forward, backward);
  EXPECT_NE(forward, draws(other, 0.01, 200));
  a.compute_outputs(0.01 * 37);
  EXPECT_EQ(a.output("y"), forward[37]);
}

// Mean and variance of 20000 samples within 4 standard errors of the parameters; the
// lag-1 correlation within 4/sqrt(n) of 0.
TEST(RandomNumber, HasTheRequestedMeanAndVariance) {
  testing::BlockHarness h("RandomNumber", {{"mean", "3"}, {"variance", "4"}, {"seed", "7"}, {"Ts", "1"}});
  const int n = 20000;
  const std::vector<double> x = draws(h, 1, n);
  double mean = 0, var = 0, lag = 0;
  for (double v : x) mean += v / n;
  for (int i = 0; i < n; ++i) var += (x[size_t(i)] - mean) * (x[size_t(i)] - mean) / (n - 1);
  for (int i = 1; i < n; ++i) lag += (x[size_t(i)] - mean) * (x[size_t(i - 1)] - mean) / ((n - 1) * var);
  EXPECT_NEAR(mean, 3.0, 4 * 2 / std::sqrt(n));
  EXPECT_NEAR(var, 4.0, 4 * 4 * std::sqrt(2.0 / n));
  EXPECT_NEAR(lag, 0.0, 4 / std::sqrt(n));
  EXPECT_TRUE(h.block().sample_time().is_discrete());
}

TEST(CounterRng, UniformsStayInsideTheOpenInterval) {
  double lo = 1, hi = 0;
  for (std::uint64_t k = 0; k < 100000; ++k) {
    const double u = counter_uniform(1, k);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
}

}  // namespace
}  // namespace blocksim::blocks
