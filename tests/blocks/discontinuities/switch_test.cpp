#include "blocks/discontinuities/switch.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace switch_test {

// Returns y for control value u2, with in1 = [1, 2] and in3 = [30, 40].
std::vector<double> run(testing::BlockHarness& h, double u2) {
  h.set_input("in1", std::vector{1.0, 2.0});
  h.set_input("in2", u2);
  h.set_input("in3", std::vector{30.0, 40.0});
  h.compute_outputs(0.0);
  return h.output_vec("y");
}

const std::vector<double> first{1.0, 2.0}, third{30.0, 40.0};

TEST(Switch, AtLeastThresholdByDefault) {
  testing::BlockHarness h("Switch");
  EXPECT_EQ(run(h, 0.0), first);
  EXPECT_EQ(run(h, -0.1), third);
  for (int in = 0; in < 3; ++in) EXPECT_TRUE(h.block().feeds_through(0, in));
  EXPECT_TRUE(h.discontinuities(0, 10).empty());
}

TEST(Switch, StrictlyAboveThreshold) {
  testing::BlockHarness h("Switch", {{"threshold", "0.5"}, {"criterion", "u2>threshold"}});
  EXPECT_EQ(run(h, 0.5), third);
  EXPECT_EQ(run(h, 0.6), first);
}

TEST(Switch, NonZero) {
  testing::BlockHarness h("Switch", {{"threshold", "7"}, {"criterion", "u2~=0"}});
  EXPECT_EQ(run(h, 0.0), third);
  EXPECT_EQ(run(h, -2.0), first);
}

TEST(Switch, RejectsUnknownCriterion) {
  EXPECT_TRUE(test_support::rejects_param("Switch", {{"criterion", "u2<threshold"}}, "criterion",
                                          "one of u2>=threshold"));
}

TEST(Switch, ChecksThatInputWidthsAgree) {
  testing::BlockHarness h("Switch", {});
  EXPECT_EQ(h.block().check_widths(std::vector<int>{3, 1, 3}), "");
  EXPECT_THAT(h.block().check_widths(std::vector<int>{3, 1, 2}),
              ::testing::HasSubstr("'in1' has width 3 and 'in3' has width 2"));
}

}  // namespace
}  // namespace blocksim::blocks
