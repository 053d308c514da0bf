#include "blocks/sources/ramp.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace ramp_test {

TEST(Ramp, HoldsThenRises) {
  testing::BlockHarness h("Ramp", {{"slope", "2"}, {"start", "1"}, {"initial", "3"}});
  h.compute_outputs(0.5);
  EXPECT_EQ(h.output("y"), 3.0);
  h.compute_outputs(1.0);
  EXPECT_EQ(h.output("y"), 3.0);
  h.compute_outputs(2.5);
  EXPECT_DOUBLE_EQ(h.output("y"), 6.0);
}

TEST(Ramp, NegativeSlopeFalls) {
  testing::BlockHarness h("Ramp", {{"slope", "-0.5"}});
  h.compute_outputs(4.0);
  EXPECT_DOUBLE_EQ(h.output("y"), -2.0);
}

TEST(Ramp, ReportsItsKink) {
  testing::BlockHarness h("Ramp", {{"start", "1"}});
  EXPECT_EQ(h.discontinuities(0.0, 10.0), std::vector{1.0});
  EXPECT_TRUE(h.discontinuities(2.0, 10.0).empty());
  EXPECT_TRUE(h.block().inputs().empty());
}

}  // namespace
}  // namespace blocksim::blocks
