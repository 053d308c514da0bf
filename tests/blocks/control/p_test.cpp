#include "blocks/control/p.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace p_test {

TEST(P, ScalesTheError) {
  testing::BlockHarness h("P", {{"Kp", "10"}});
  h.set_input("u", std::vector{0.05, -0.2});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{0.5, -2.0}));
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  EXPECT_EQ(h.block().num_states(), 0);
}

TEST(P, NeedsKp) {
  EXPECT_TRUE(test_support::rejects_param("P", {}, "Kp", "missing required parameter 'Kp'"));
}

}  // namespace
}  // namespace blocksim::blocks
