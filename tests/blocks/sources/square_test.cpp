#include "blocks/sources/square.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace square_test {

double at(testing::BlockHarness& h, double t) {
  h.compute_outputs(t);
  return h.output("y");
}

// The square wave is amplitude * sign(sin(2 pi f t + phase)) away from its edges.
TEST(Square, IsTheSignOfTheSine) {
  testing::BlockHarness h("Square", {{"amplitude", "2"}, {"frequency", "1.5"}, {"phase", "1"}});
  for (double t = 0.013; t < 3; t += 0.0371) {
    const double s = std::sin(2 * std::numbers::pi * 1.5 * t + 1);
    if (std::abs(s) > 1e-6) {
      EXPECT_EQ(at(h, t), s > 0 ? 2.0 : -2.0) << t;
    }
  }
  for (double e : h.discontinuities(0, 3)) EXPECT_NEAR(std::sin(2 * std::numbers::pi * 1.5 * e + 1), 0.0, 1e-12);
  EXPECT_EQ(h.discontinuities(0, 3).size(), 9u);  // two edges per cycle, 4.5 cycles
}

TEST(Sawtooth, RisesFromMinusToPlusAmplitudeEachPeriod) {
  testing::BlockHarness h("Sawtooth", {{"amplitude", "1"}, {"frequency", "2"}});
  EXPECT_DOUBLE_EQ(at(h, 0.0), -1.0);
  EXPECT_DOUBLE_EQ(at(h, 0.125), -0.5);
  EXPECT_DOUBLE_EQ(at(h, 0.375), 0.5);
  EXPECT_DOUBLE_EQ(at(h, 0.5), -1.0);  // the jump back
  EXPECT_EQ(h.discontinuities(0, 2).size(), 5u);
}

}  // namespace
}  // namespace blocksim::blocks
