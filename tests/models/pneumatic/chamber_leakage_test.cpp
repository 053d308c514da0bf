#include "models/pneumatic/chamber_leakage.h"

#include <gtest/gtest.h>

#include <numbers>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim::pneumatic {
namespace chamber_leakage_test {

// K = pi d h^3 / (24 mu l R T) with the defaults d = 15 mm, h = 3 um, l = 3 mm.
TEST(ChamberLeakage, IsLaminarGapFlowInTheSquaresOfThePressures) {
  testing::BlockHarness h("ChamberLeakage");
  const double k = std::numbers::pi * 0.015 * 27e-18 / (24 * 1.81e-5 * 3e-3 * 287 * 293.15);
  h.set_input("PA", 5e5);
  h.set_input("PB", 1e5);
  h.compute_outputs(0);
  EXPECT_NEAR(h.output("mdot"), k * (25e10 - 1e10), 1e-20);
  EXPECT_GT(h.output("mdot"), 0.0);  // from the higher pressure to the lower
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  // A few milligrams per second at 4 bar across: small beside the valve's ~7 g/s.
  EXPECT_GT(h.output("mdot"), 1e-6);
  EXPECT_LT(h.output("mdot"), 1e-4);
  testing::BlockHarness sealed("ChamberLeakage", {{"h", "0"}});
  sealed.set_input("PA", 5e5);
  sealed.set_input("PB", 1e5);
  sealed.compute_outputs(0);
  EXPECT_EQ(sealed.output("mdot"), 0.0);
}

}  // namespace
}  // namespace blocksim::pneumatic
