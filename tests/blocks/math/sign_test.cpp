#include "blocks/math/sign.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace sign_test {

TEST(Sign, MinusOneZeroOrOne) {
  testing::BlockHarness h("Sign");
  h.set_input("u", std::vector{-2.0, 0.0, 3e-300, -0.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-1.0, 0.0, 1.0, 0.0}));
  EXPECT_TRUE(h.block().feeds_through(0, 0));
}

}  // namespace
}  // namespace blocksim::blocks
