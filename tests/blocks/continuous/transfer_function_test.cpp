#include "blocks/continuous/transfer_function.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace transfer_function_test {

// 1/(s^2 + 3s + 2): y'' + 3y' + 2y = u with x0 = y, x1 = y'.
TEST(TransferFunction, StrictlyProperSecondOrderMatchesTheOde) {
  testing::BlockHarness h("TransferFunction", {{"num", "1"}, {"den", "[1, 3, 2]"}});
  ASSERT_EQ(h.block().num_states(), 2);
  EXPECT_EQ(h.states(), (std::vector{0.0, 0.0}));
  h.set_state("x", 0.4, 0);
  h.set_state("x", -0.7, 1);
  h.set_input("u", 1.5);
  auto dx = h.derivatives(0.0);
  EXPECT_DOUBLE_EQ(dx[0], -0.7);
  EXPECT_DOUBLE_EQ(dx[1], 2.8);  // 1.5 - 2*0.4 - 3*(-0.7)
  EXPECT_DOUBLE_EQ(h.output("y"), 0.4);
  EXPECT_FALSE(h.block().feeds_through(0, 0));
}

TEST(TransferFunction, NormalisesByLeadingDenominatorAndHasDcGain) {
  // (2s + 10)/(2s^2 + 6s + 4) = (s + 5)/(s^2 + 3s + 2), DC gain 5/2.
  testing::BlockHarness h("TransferFunction", {{"num", "2, 10"}, {"den", "2, 6, 4"}});
  h.set_input("u", 1.0);
  h.set_state("x", 0.5, 0);  // steady state for u = 1: 2*x0 = u, x1 = 0
  h.set_state("x", 0.0, 1);
  auto dx = h.derivatives(0.0);
  EXPECT_DOUBLE_EQ(dx[0], 0.0);
  EXPECT_DOUBLE_EQ(dx[1], 0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 2.5);
  // Away from steady state: y = 5*x0 + 1*x1.
  h.set_state("x", 0.4, 0);
  h.set_state("x", -0.7, 1);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 1.3);
}

TEST(TransferFunction, BiproperFeedsThrough) {
  // (3s^2 + s + 2)/(s^2 + 3s + 2): y = 3u + (2 - 3*2) x0 + (1 - 3*3) x1.
  testing::BlockHarness h("TransferFunction", {{"num", "3, 1, 2"}, {"den", "1, 3, 2"}});
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  h.set_input("u", 1.0);
  h.set_state("x", 0.5, 0);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 1.0);  // DC gain 2/2
  h.set_state("x", 0.4, 0);
  h.set_state("x", -0.7, 1);
  h.set_input("u", 2.0);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 6.0 - 1.6 + 5.6);
}

TEST(TransferFunction, LeadingZerosInNumDoNotCount) {
  testing::BlockHarness h("TransferFunction", {{"num", "0, 0, 1"}, {"den", "1, 3, 2"}});
  EXPECT_FALSE(h.block().feeds_through(0, 0));
  h.set_state("x", 0.4, 0);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.4);
}

TEST(TransferFunction, ZeroOrderIsAGain) {
  testing::BlockHarness h("TransferFunction", {{"num", "4"}, {"den", "2"}});
  EXPECT_EQ(h.block().num_states(), 0);
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  h.set_input("u", 1.5);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), 3.0);
}

TEST(TransferFunction, FirstOrderLag) {
  // 1/(0.5 s + 1): dx = (u - x)/0.5 in the normalised form dx = u - 2x, y = 2x.
  testing::BlockHarness h("TransferFunction", {{"num", "1"}, {"den", "0.5, 1"}});
  h.set_state("x", 0.25);
  h.set_input("u", 1.0);
  auto dx = h.derivatives(0.0);
  EXPECT_DOUBLE_EQ(dx[0], 0.5);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.5);
}

TEST(TransferFunction, RejectsImproperAndBadDenominator) {
  EXPECT_TRUE(test_support::rejects_param("TransferFunction", {{"num", "1, 0, 0"}, {"den", "1, 1"}},
                                          "num", "improper.*degree 2.*degree 1"));
  EXPECT_TRUE(test_support::rejects_param("TransferFunction", {{"num", "1"}, {"den", "0, 1"}},
                                          "den", "leading coefficient of 0"));
  EXPECT_TRUE(test_support::rejects_param("TransferFunction", {{"num", "1"}}, "den", "missing"));
  EXPECT_TRUE(test_support::rejects_param("TransferFunction", {{"num", ""}, {"den", "1"}}, "num",
                                          "must not be empty"));
}

}  // namespace
}  // namespace blocksim::blocks
