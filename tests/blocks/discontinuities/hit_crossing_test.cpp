#include "blocks/discontinuities/hit_crossing.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace hit_crossing_test {

TEST(HitCrossing, DeclaresItsLevelAndDirectionAndCountsCrossings) {
  testing::BlockHarness h("HitCrossing", {{"offset", "2"}, {"direction", "falling"}});
  ASSERT_EQ(h.block().zero_crossings_decl().size(), 1u);
  EXPECT_EQ(h.block().zero_crossings_decl()[0].direction, Crossing::Falling);
  h.set_input("u", 3.5);
  EXPECT_EQ(h.zero_crossings(0), (std::vector{1.5}));
  EXPECT_EQ(h.output("count"), 0.0);
  h.set_crossing("level", -1);
  h.on_crossing(1);
  h.on_crossing(2);
  h.compute_outputs(2);
  EXPECT_EQ(h.output("count"), 2.0);
}

}  // namespace
}  // namespace blocksim::blocks
