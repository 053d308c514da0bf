#include "blocks/sinks/terminator.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace terminator_test {

TEST(Terminator, TakesAnyWidthAndOutputsNothing) {
  testing::BlockHarness h("Terminator");
  ASSERT_EQ(h.block().find_input("u"), 0);
  EXPECT_TRUE(h.block().inputs()[0].width.inherit);
  EXPECT_TRUE(h.block().outputs_decl().empty());
  EXPECT_EQ(h.block().num_states(), 0);
  h.set_input("u", std::vector{1.0, 2.0, 3.0});
  EXPECT_NO_THROW(h.compute_outputs(0.0));
}

}  // namespace
}  // namespace blocksim::blocks
