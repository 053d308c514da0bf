#include "blocks/sources/clock.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace clock_test {

TEST(Clock, OutputsTime) {
  testing::BlockHarness h("Clock");
  h.compute_outputs(3.25);
  EXPECT_EQ(h.output("y"), 3.25);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), 0.0);
  EXPECT_TRUE(h.block().inputs().empty());
}

}  // namespace
}  // namespace blocksim::blocks
