#include "blocks/math/gain.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace gain_test {

TEST(Gain, ScalesEveryElement) {
  testing::BlockHarness h("Gain", {{"K", "2.5"}});
  h.set_input("u", std::vector{1.0, -2.0, 4.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{2.5, -5.0, 10.0}));
}

TEST(Gain, FeedsThroughItsInput) {
  testing::BlockHarness h("Gain", {{"K", "3"}});
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  EXPECT_EQ(h.block().num_states(), 0);
}

}  // namespace
}  // namespace blocksim::blocks
