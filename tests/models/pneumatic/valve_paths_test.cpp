#include "models/pneumatic/valve_paths.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim::pneumatic {
namespace valve_paths_test {

std::vector<double> areas(testing::BlockHarness& h) {
  return {h.output("area_PA"), h.output("area_AE"), h.output("area_PB"), h.output("area_BE")};
}

TEST(ValvePaths, OpensSupplyToAAndBToExhaustForAPositiveArea) {
  testing::BlockHarness h("ValvePaths");
  h.set_input("A", 2e-6);
  h.compute_outputs(0);
  EXPECT_EQ(areas(h), (std::vector{2e-6, 0.0, 0.0, 2e-6}));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  h.set_input("A", -3e-6);
  h.compute_outputs(0);
  EXPECT_EQ(areas(h), (std::vector{0.0, 3e-6, 3e-6, 0.0}));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
}

// Held in its mode past zero (before the crossing is located) no path goes negative.
TEST(ValvePaths, AHeldModeNeverGivesANegativeArea) {
  testing::BlockHarness h("ValvePaths");
  h.set_follow_modes(false);
  h.set_input("A", 1e-6);
  h.update_modes(0);
  h.set_input("A", -1e-9);
  h.compute_outputs(0);
  EXPECT_EQ(areas(h), (std::vector{0.0, 0.0, 0.0, 0.0}));
  h.set_crossing("A=0", -1);
  h.update_modes(0);
  EXPECT_EQ(h.mode("direction"), -1);
}

}  // namespace
}  // namespace blocksim::pneumatic
