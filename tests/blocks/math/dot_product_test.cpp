#include "blocks/math/dot_product.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim::blocks {
namespace dot_product_test {

TEST(DotProduct, SumsTheElementwiseProducts) {
  testing::BlockHarness h("DotProduct");
  h.set_input("u1", std::vector{1.0, 2.0, 3.0});
  h.set_input("u2", std::vector{4.0, -5.0, 6.0});
  h.compute_outputs(0);
  EXPECT_DOUBLE_EQ(h.output("y"), 12.0);
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  EXPECT_EQ(h.block().check_widths(std::vector{3, 2}), "inputs 'u1' and 'u2' must have the same width, got 3 and 2");
}

}  // namespace
}  // namespace blocksim::blocks
