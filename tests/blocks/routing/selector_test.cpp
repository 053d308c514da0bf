#include "blocks/routing/selector.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace selector_test {

TEST(Selector, PicksOneBasedIndicesInAnyOrder) {
  testing::BlockHarness h("Selector", {{"indices", "3, 1, 3"}});
  h.set_input("u", std::vector{10.0, 20.0, 30.0});
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{30.0, 10.0, 30.0}));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  EXPECT_EQ(h.block().check_widths(std::vector{2}),
            "parameter 'indices' selects element 3 of input 'u', which has width 2");
  EXPECT_TRUE(test_support::rejects_param("Selector", {{"indices", "0"}}, "indices", "one-based"));
}

}  // namespace
}  // namespace blocksim::blocks
