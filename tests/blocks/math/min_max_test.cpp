#include "blocks/math/min_max.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace min_max_test {

void set_three(testing::BlockHarness& h) {
  h.set_input("in1", std::vector{1.0, 5.0});
  h.set_input("in2", std::vector{3.0, -2.0});
  h.set_input("in3", std::vector{2.0, 2.0});
}

TEST(MinMax, MinElementwise) {
  testing::BlockHarness h("MinMax", {{"function", "min"}, {"inputs", "3"}});
  set_three(h);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.0, -2.0}));
}

TEST(MinMax, MaxElementwise) {
  testing::BlockHarness h("MinMax", {{"function", "max"}, {"inputs", "3"}});
  set_three(h);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{3.0, 5.0}));
  for (int in = 0; in < 3; ++in) EXPECT_TRUE(h.block().feeds_through(0, in));
}

TEST(MinMax, RejectsBadParameters) {
  EXPECT_TRUE(test_support::rejects_param("MinMax", {{"function", "median"}}, "function",
                                          "one of min, max"));
  EXPECT_TRUE(test_support::rejects_param("MinMax", {{"inputs", "1"}}, "inputs", "between 2 and 10000 ports"));
}

TEST(MinMax, ChecksThatInputWidthsAgree) {
  testing::BlockHarness h("MinMax", {{"inputs", "3"}});
  EXPECT_EQ(h.block().check_widths(std::vector<int>{4, 4, 4}), "");
  EXPECT_THAT(h.block().check_widths(std::vector<int>{4, 2, 4}),
              ::testing::HasSubstr("'in1' has width 4 and 'in2' has width 2"));
}

}  // namespace
}  // namespace blocksim::blocks
