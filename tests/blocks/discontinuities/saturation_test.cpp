#include "blocks/discontinuities/saturation.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace saturation_test {

TEST(Saturation, ClampsEveryElement) {
  testing::BlockHarness h("Saturation");
  h.set_input("u", std::vector{-3.0, 0.5, 2.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-1.0, 0.5, 1.0}));
  EXPECT_TRUE(h.block().feeds_through(0, 0));
}

TEST(Saturation, OneSidedLimit) {
  testing::BlockHarness h("Saturation", {{"lower", "-inf"}, {"upper", "10"}});
  h.set_input("u", std::vector{-1e9, 12.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-1e9, 10.0}));
}

TEST(Saturation, RejectsLowerAboveUpper) {
  EXPECT_TRUE(test_support::rejects_param("Saturation", {{"lower", "2"}, {"upper", "1"}}, "lower",
                                          "above 'upper'.*swap"));
  EXPECT_TRUE(test_support::rejects_param("Saturation", {{"upper", "0/0"}}, "upper", "not finite"));
}

}  // namespace
}  // namespace blocksim::blocks

namespace blocksim::blocks {
namespace saturation_test {

// With detection on the engine holds the mode between events: the output keeps its
// formula even where the input has crossed the limit, until the crossing is located.
TEST(Saturation, ModeHoldsTheFormulaUntilTheCrossing) {
  testing::BlockHarness h("Saturation", {{"lower", "-1"}, {"upper", "1"}});
  h.set_follow_modes(false);
  h.set_input("u", std::vector{1.2, -0.5});
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.2, -0.5}));  // both linear
  const std::vector<double> g = h.zero_crossings(0), want{2.2, 0.5, 0.2, -1.5};  // lower[1..2], upper[1..2]
  ASSERT_EQ(g.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(g[i], want[i], 1e-15);
  h.set_crossing("upper", 1, 0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("region", 0), 1);
  EXPECT_EQ(h.mode("region", 1), 0);
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.0, -0.5}));
  // Leaving: at the located crossing u is on the limit; falling means linear.
  h.clear_crossings();
  h.set_input("u", std::vector{1.0, -0.5});
  h.set_crossing("upper", -1, 0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("region", 0), 0);
}

}  // namespace
}  // namespace blocksim::blocks
