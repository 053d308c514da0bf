#include "blocks/discrete/sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blocks/sources/counter_rng.h"
#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace sensor_test {

TEST(Sensor, QuantisesAndClipsWithoutNoise) {
  testing::BlockHarness h("Sensor", {{"q", "0.01"}, {"lower", "0"}, {"upper", "1"}, {"Ts", "1e-3"}});
  for (auto [u, want] : {std::pair{0.123, 0.12}, {0.126, 0.13}, {-0.5, 0.0}, {7.0, 1.0}}) {
    h.set_input("u", u);
    h.compute_outputs(0);
    EXPECT_NEAR(h.output("y"), want, 1e-15) << u;
  }
  EXPECT_TRUE(h.block().sample_time().is_discrete());
  EXPECT_EQ(h.block().input_rates(), InputRates::Any);
}

// The noise of sample k is sigma * n(seed, k): the same at every evaluation of that
// sample, with the requested spread over many.
TEST(Sensor, NoiseIsSeededPerSample) {
  testing::BlockHarness h("Sensor", {{"sigma", "0.2"}, {"seed", "5"}, {"Ts", "0.01"}});
  h.set_input("u", 1.0);
  double sq = 0;
  const int n = 10000;
  for (int k = 0; k < n; ++k) {
    h.compute_outputs(k * 0.01);
    EXPECT_DOUBLE_EQ(h.output("y"), 1.0 + 0.2 * counter_normal(5, static_cast<std::uint64_t>(k)));
    sq += (h.output("y") - 1) * (h.output("y") - 1);
  }
  EXPECT_NEAR(std::sqrt(sq / n), 0.2, 4 * 0.2 / std::sqrt(2.0 * n));
}

}  // namespace
}  // namespace blocksim::blocks
