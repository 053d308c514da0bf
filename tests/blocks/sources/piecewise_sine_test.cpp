#include "blocks/sources/piecewise_sine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace piecewise_sine_test {

using std::numbers::pi;

// The E4 reference: 0.2 Hz for 0-10 s, 1 Hz for 10-20 s, 0.5 Hz after.
testing::BlockHarness e4() {
  return testing::BlockHarness("PiecewiseSine", {{"amplitude", "0.1"},
                                                 {"bias", "0.25"},
                                                 {"frequencies", "0.2, 1, 0.5"},
                                                 {"switch_times", "10, 20"}});
}

TEST(PiecewiseSine, PhaseAccumulatesOverSegments) {
  auto h = e4();
  // theta(10) = 2*pi*0.2*10 = 4*pi; theta(12.25) = 4*pi + 2*pi*1*2.25 = 8.5*pi.
  h.compute_outputs(12.25);
  EXPECT_NEAR(h.output("y"), 0.35, 1e-12);
  EXPECT_NEAR(h.output("dy"), 0.0, 1e-12);
  // theta(20) = 4*pi + 2*pi*10 = 24*pi; theta(25.5) = 24*pi + 2*pi*0.5*5.5 = 29.5*pi.
  h.compute_outputs(25.5);
  EXPECT_NEAR(h.output("y"), 0.15, 1e-12);
  // theta(26) = 30*pi: rising through the bias at 2*pi*0.5*0.1.
  h.compute_outputs(26.0);
  EXPECT_NEAR(h.output("y"), 0.25, 1e-12);
  EXPECT_NEAR(h.output("dy"), 0.1 * pi, 1e-12);
}

TEST(PiecewiseSine, FirstSegmentIsAPlainSine) {
  auto h = e4();
  h.compute_outputs(1.25);  // theta = 2*pi*0.2*1.25 = pi/2
  EXPECT_NEAR(h.output("y"), 0.35, 1e-12);
}

TEST(PiecewiseSine, ContinuousAtSwitchesWithPhaseOffset) {
  testing::BlockHarness h("PiecewiseSine", {{"amplitude", "2"},
                                            {"frequencies", "0.3, 1.7"},
                                            {"switch_times", "1.25"},
                                            {"phase", "0.3"}});
  const double ts = 1.25, eps = 1e-10;
  h.compute_outputs(ts - eps);
  double y_left = h.output("y"), dy_left = h.output("dy");
  h.compute_outputs(ts);
  double y_at = h.output("y"), dy_at = h.output("dy");
  // theta(1.25) = 0.3 + 2*pi*0.3*1.25 = 0.3 + 0.75*pi.
  EXPECT_NEAR(y_at, 2 * std::sin(0.3 + 0.75 * pi), 1e-12);
  EXPECT_NEAR(y_left, y_at, 1e-8);
  // The frequency, hence dy, jumps by the factor 1.7/0.3.
  EXPECT_NEAR(dy_at / dy_left, 1.7 / 0.3, 1e-6);
  // theta(2) = 0.3 + 0.75*pi + 2*pi*1.7*0.75 = 0.3 + 3.3*pi.
  h.compute_outputs(2.0);
  EXPECT_NEAR(h.output("y"), 2 * std::sin(0.3 + 3.3 * pi), 1e-12);
}

TEST(PiecewiseSine, SwitchTimesAreDiscontinuities) {
  auto h = e4();
  EXPECT_EQ(h.discontinuities(0, 30), (std::vector{10.0, 20.0}));
  EXPECT_EQ(h.discontinuities(15, 30), std::vector{20.0});
  EXPECT_TRUE(h.block().inputs().empty());
}

TEST(PiecewiseSine, OneFrequencyNeedsNoSwitchTimes) {
  testing::BlockHarness h("PiecewiseSine", {{"frequencies", "0.25"}});
  h.compute_outputs(1.0);  // theta = pi/2
  EXPECT_NEAR(h.output("y"), 1.0, 1e-12);
  EXPECT_TRUE(h.discontinuities(0, 10).empty());
}

TEST(PiecewiseSine, RejectsBadSwitchTimes) {
  EXPECT_TRUE(test_support::rejects_param("PiecewiseSine",
                                          {{"frequencies", "0.2, 1, 0.5"}, {"switch_times", "10"}},
                                          "switch_times", "needs 2 entries.*got 1"));
  EXPECT_TRUE(test_support::rejects_param(
      "PiecewiseSine", {{"frequencies", "0.2, 1, 0.5"}, {"switch_times", "20, 10"}}, "switch_times",
      "strictly increasing"));
  EXPECT_TRUE(test_support::rejects_param("PiecewiseSine", {}, "frequencies", "missing"));
}

}  // namespace
}  // namespace blocksim::blocks
