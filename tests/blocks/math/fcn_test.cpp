#include "blocks/math/fcn.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace {

using std::numbers::pi;

TEST(Fcn, EvaluatesSeveralInputs) {
  testing::BlockHarness h("Fcn", {{"expr", "u1*sin(u2) + in3"}, {"inputs", "3"}});
  h.set_input("in1", 2.0);
  h.set_input("in2", pi / 6);
  h.set_input("in3", 0.25);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), 1.25, 1e-12);
  // Evaluated afresh each time, not cached from the first call.
  h.set_input("in1", -4.0);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), -1.75, 1e-12);
  for (int in = 0; in < 3; ++in) EXPECT_TRUE(h.block().feeds_through(0, in));
}

TEST(Fcn, OneInputIsCalledU) {
  testing::BlockHarness h("Fcn", {{"expr", "2*u + u1 + pi"}});
  ASSERT_EQ(h.block().find_input("u"), 0);
  h.set_input("u", 1.5);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), 4.5 + pi, 1e-12);
}

TEST(Fcn, KnowsEAndConditionals) {
  testing::BlockHarness h("Fcn", {{"expr", "u > 0 ? e^u : -1"}});
  h.set_input("u", 1.0);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), std::numbers::e, 1e-12);
  h.set_input("u", -3.0);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), -1.0);
}

TEST(Fcn, RejectsBadExpressions) {
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "x + 1"}}, "expr",
                                          "cannot compile 'x \\+ 1'.*u, u1, in1"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "u*("}}, "expr", "cannot compile"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "u2"}, {"inputs", "1"}}, "expr",
                                          "cannot compile"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "u, 1"}}, "expr", "one value"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {}, "expr", "missing"));
  EXPECT_TRUE(
      test_support::rejects_param("Fcn", {{"expr", "u"}, {"inputs", "0"}}, "inputs", "> 0"));
}

}  // namespace
}  // namespace blocksim::blocks
