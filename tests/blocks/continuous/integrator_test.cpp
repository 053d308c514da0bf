#include "blocks/continuous/integrator.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace integrator_test {

TEST(Integrator, DerivativeIsTheInputAndOutputTheState) {
  testing::BlockHarness h("Integrator", {{"x0", "0.5"}, {"width", "2"}});
  EXPECT_EQ(h.state("x", 0), 0.5);
  EXPECT_EQ(h.state("x", 1), 0.5);
  h.set_state("x", -3.0, 1);
  h.set_input("u", std::vector{2.0, -7.0});
  EXPECT_EQ(h.derivatives(0.0), (std::vector{2.0, -7.0}));
  EXPECT_EQ(h.output_vec("y"), (std::vector{0.5, -3.0}));
}

TEST(Integrator, OutputDoesNotFeedThrough) {
  testing::BlockHarness h("Integrator");
  EXPECT_FALSE(h.block().feeds_through(0, 0));
  EXPECT_EQ(h.block().num_states(), 1);
}

TEST(Integrator, HoldsAtALimitOnlyWhenPushedOutward) {
  testing::BlockHarness h("Integrator", {{"upper", "1"}, {"lower", "-1"}});
  h.set_state("x", 1.0);
  h.set_input("u", 2.0);
  EXPECT_EQ(h.derivatives(0)[0], 0.0);
  h.set_input("u", -2.0);
  EXPECT_EQ(h.derivatives(0)[0], -2.0);
  h.set_state("x", -1.0);
  h.set_input("u", -3.0);
  EXPECT_EQ(h.derivatives(0)[0], 0.0);
  h.set_input("u", 3.0);
  EXPECT_EQ(h.derivatives(0)[0], 3.0);
  h.set_state("x", 0.2);
  h.set_input("u", 5.0);
  EXPECT_EQ(h.derivatives(0)[0], 5.0);
}

TEST(Integrator, OutputIsClampedWhenTheStateOvershoots) {
  testing::BlockHarness h("Integrator", {{"upper", "1"}, {"lower", "-1"}});
  h.set_state("x", 1.2);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), 1.0);
  h.set_state("x", -1.5);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), -1.0);
}

TEST(Integrator, RejectsInconsistentLimits) {
  EXPECT_TRUE(test_support::rejects_param("Integrator", {{"lower", "2"}, {"upper", "1"}}, "lower",
                                          "above 'upper'"));
  EXPECT_TRUE(test_support::rejects_param("Integrator", {{"x0", "5"}, {"upper", "1"}}, "x0",
                                          "outside \\[lower, upper\\]"));
  EXPECT_TRUE(test_support::rejects_param("Integrator", {{"width", "0"}}, "width", "between 1 and 10000 ports"));
  EXPECT_TRUE(test_support::rejects_param("Integrator", {{"x0", "inf"}}, "x0", "not finite"));
}

}  // namespace
}  // namespace blocksim::blocks
