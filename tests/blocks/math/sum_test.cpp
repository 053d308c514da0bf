#include "blocks/math/sum.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace sum_test {

TEST(Sum, AddsAndSubtractsBySign) {
  testing::BlockHarness h("Sum", {{"signs", "+-+"}});
  h.set_input("in1", std::vector{1.0, 2.0});
  h.set_input("in2", std::vector{10.0, 20.0});
  h.set_input("in3", std::vector{0.5, 0.25});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-8.5, -17.75}));
}

TEST(Sum, DefaultAddsTwoInputs) {
  testing::BlockHarness h("Sum");
  h.set_input("in1", 0.35);
  h.set_input("in2", -0.25);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.1);
  EXPECT_EQ(h.block().find_input("in3"), -1);
}

TEST(Sum, ErrorOfReferenceMinusMeasurement) {
  testing::BlockHarness h("Sum", {{"signs", "+-"}});
  h.set_input("in1", 0.35);
  h.set_input("in2", 0.25);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.35 - 0.25);
}

TEST(Sum, FeedsThroughEveryInput) {
  testing::BlockHarness h("Sum", {{"signs", "+--"}});
  ASSERT_EQ(h.block().inputs().size(), 3u);
  for (int in = 0; in < 3; ++in) EXPECT_TRUE(h.block().feeds_through(0, in));
  EXPECT_TRUE(h.block().inputs()[2].width.inherit);
}

TEST(Sum, RejectsOtherCharacters) {
  EXPECT_TRUE(
      test_support::rejects_param("Sum", {{"signs", "+*"}}, "signs", "only the characters"));
  EXPECT_TRUE(test_support::rejects_param("Sum", {{"signs", ""}}, "signs", "empty"));
  EXPECT_TRUE(test_support::rejects_param("Sum", {{"signs", std::string(10001, '+')}}, "signs",
                                          "between 1 and 10000 characters \\(one per port\\), got 10001"));
}

TEST(Sum, ChecksThatInputWidthsAgree) {
  testing::BlockHarness h("Sum", {{"signs", "+-+"}});
  EXPECT_EQ(h.block().check_widths(std::vector<int>{2, 2, 2}), "");
  EXPECT_THAT(h.block().check_widths(std::vector<int>{2, 2, 1}),
              ::testing::HasSubstr("'in1' has width 2 and 'in3' has width 1"));
}

}  // namespace
}  // namespace blocksim::blocks
