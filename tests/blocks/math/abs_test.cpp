#include "blocks/math/abs.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace abs_test {

TEST(Abs, MagnitudeOfEveryElement) {
  testing::BlockHarness h("Abs");
  h.set_input("u", std::vector{-2.0, 0.0, 3.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{2.0, 0.0, 3.0}));
  EXPECT_TRUE(h.block().feeds_through(0, 0));
}

}  // namespace
}  // namespace blocksim::blocks
