#include "blocks/continuous/derivative.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace derivative_test {

TEST(Derivative, FilterStateForm) {
  testing::BlockHarness h("Derivative", {{"N", "100"}});
  h.set_input("u", 2.0);
  h.set_state("F", 1.5);
  auto dx = h.derivatives(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 50.0);  // 100*(2 - 1.5)
  EXPECT_DOUBLE_EQ(dx[0], 50.0);
}

TEST(Derivative, StartsAtRestOnItsInput) {
  testing::BlockHarness h("Derivative", {{"N", "20"}});
  h.set_input("u", 3.0);
  h.initialize(0.0);
  EXPECT_EQ(h.state("F"), 3.0);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), 0.0);
}

TEST(Derivative, TracksARampSlope) {
  // For u = 2t the filtered derivative settles at F = u - 2/N, so y = 2.
  testing::BlockHarness h("Derivative", {{"N", "50"}});
  h.set_input("u", 2.0 * 3.0);
  h.set_state("F", 6.0 - 2.0 / 50);
  h.compute_outputs(3.0);
  EXPECT_NEAR(h.output("y"), 2.0, 1e-12);
}

TEST(Derivative, FeedsThroughAndRejectsBadN) {
  testing::BlockHarness h("Derivative");
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  EXPECT_TRUE(test_support::rejects_param("Derivative", {{"N", "0"}}, "N", "> 0"));
}

}  // namespace
}  // namespace blocksim::blocks
