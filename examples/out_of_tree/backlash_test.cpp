// Backlash alone, through the block library as blocksim loads it and the installed
// BlockHarness: the dead-zone formula in each region, the surfaces, the mode chosen
// at a located crossing, and the partials against finite differences.
#include <gtest/gtest.h>

#include "framework/plugin.h"
#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace {

using blocksim::testing::BlockHarness;

class BacklashTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { blocksim::load_plugin(BACKLASH_LIBRARY); }
  // width 0.5 (half width 0.25), T = 0.01 s, driven side at y.
  static BlockHarness at(double u, double y) {
    BlockHarness h("ExampleBacklash", {{"width", "0.5"}, {"T", "0.01"}});
    h.set_input("u", u);
    h.set_state("y", y);
    return h;
  }
};

TEST_F(BacklashTest, InsideThePlayTheDrivenSideHolds) {
  BlockHarness h = at(0.1, 0.0);
  h.derivatives(0.0);
  EXPECT_EQ(h.mode("contact"), 0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.0);
  EXPECT_DOUBLE_EQ(h.derivative("y"), 0.0);
}

TEST_F(BacklashTest, InContactItFollowsAtHalfTheWidth) {
  BlockHarness up = at(1.0, 0.0);
  up.derivatives(0.0);
  EXPECT_EQ(up.mode("contact"), 1);
  EXPECT_DOUBLE_EQ(up.derivative("y"), (1.0 - 0.0 - 0.25) / 0.01);
  BlockHarness down = at(-1.0, 0.0);
  down.derivatives(0.0);
  EXPECT_EQ(down.mode("contact"), -1);
  EXPECT_DOUBLE_EQ(down.derivative("y"), (-1.0 - 0.0 + 0.25) / 0.01);
}

TEST_F(BacklashTest, SurfacesAreTheEdgesOfThePlay) {
  BlockHarness h = at(1.0, 0.5);
  h.zero_crossings(0.0);
  EXPECT_DOUBLE_EQ(h.zero_crossing("upper"), 0.5 - 0.25);
  EXPECT_DOUBLE_EQ(h.zero_crossing("lower"), 0.5 + 0.25);
}

TEST_F(BacklashTest, AtALocatedCrossingItsDirectionChoosesTheMode) {
  BlockHarness h = at(0.25, 0.0);  // exactly at the upper edge
  h.set_follow_modes(false);
  h.compute_outputs(0.0);
  h.set_crossing("upper", +1);
  h.update_modes(0.0);
  EXPECT_EQ(h.mode("contact"), 1);
  h.clear_crossings();
  h.set_crossing("upper", -1);
  h.update_modes(0.0);
  EXPECT_EQ(h.mode("contact"), 0);
}

TEST_F(BacklashTest, PartialsMatchFiniteDifferencesInEveryRegion) {
  for (double u : {-1.0, 0.1, 1.0}) {
    BlockHarness h = at(u, 0.05);
    EXPECT_TRUE(blocksim::testing::partials_mismatches(h, 0.0).empty()) << "u = " << u;
  }
}

TEST_F(BacklashTest, ANegativeWidthIsRejected) {
  EXPECT_ANY_THROW(BlockHarness("ExampleBacklash", {{"width", "-0.1"}}));
}

}  // namespace
