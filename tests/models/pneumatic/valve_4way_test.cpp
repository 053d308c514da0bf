#include "models/pneumatic/valve_4way.h"

#include <gtest/gtest.h>

#include <string>

#include "framework/testing/block_harness.h"

namespace blocksim::pneumatic {
namespace valve_4way_test {

struct Areas {
  double PA, AE, PB, BE;
};

Areas run(testing::BlockHarness& h, double u) {
  h.set_input("u", u);
  h.compute_outputs(0.0);
  return {h.output("area_PA"), h.output("area_AE"), h.output("area_PB"), h.output("area_BE")};
}

TEST(Valve4Way, FullOpeningMatchesTheModel) {
  testing::BlockHarness h("Valve4Way");
  const Areas a = run(h, 10.0);
  EXPECT_NEAR(h.output("X"), 3.158e-3, 1e-15);
  EXPECT_NEAR(h.output("Av"), 7.83e-6, 7.83e-9);  // 0.1 %
  EXPECT_NEAR(h.output("Av"), 7.832747609228868e-06, 1e-18);
  EXPECT_EQ(a.PA, h.output("Av"));
  EXPECT_EQ(a.BE, h.output("Av"));
  EXPECT_EQ(a.PB, 0.0);
  EXPECT_EQ(a.AE, 0.0);
}

TEST(Valve4Way, NegativeVoltageOpensSupplyToBAndAToExhaust) {
  testing::BlockHarness h("Valve4Way");
  const Areas a = run(h, -4.0);
  EXPECT_NEAR(h.output("X"), -1.2632e-3, 1e-15);
  // (3.158e-4 * 4)^2 * pi/4
  EXPECT_NEAR(h.output("Av"), 1.2532396174766188e-06, 1e-18);
  EXPECT_EQ(a.PB, h.output("Av"));
  EXPECT_EQ(a.AE, h.output("Av"));
  EXPECT_EQ(a.PA, 0.0);
  EXPECT_EQ(a.BE, 0.0);
}

TEST(Valve4Way, ZeroVoltageClosesEverything) {
  testing::BlockHarness h("Valve4Way");
  const Areas a = run(h, 0.0);
  EXPECT_EQ(h.output("X"), 0.0);
  EXPECT_EQ(h.output("Av"), 0.0);
  EXPECT_EQ(a.PA, 0.0);
  EXPECT_EQ(a.AE, 0.0);
  EXPECT_EQ(a.PB, 0.0);
  EXPECT_EQ(a.BE, 0.0);
}

TEST(Valve4Way, ClampsBeyondUmax) {
  testing::BlockHarness h("Valve4Way");
  run(h, 25.0);
  EXPECT_NEAR(h.output("X"), 3.158e-3, 1e-15);
  EXPECT_NEAR(h.output("Av"), 7.832747609228868e-06, 1e-18);
  const Areas a = run(h, -12.0);
  EXPECT_NEAR(h.output("X"), -3.158e-3, 1e-15);
  EXPECT_NEAR(a.PB, 7.832747609228868e-06, 1e-18);

  testing::BlockHarness h5("Valve4Way", {{"umax", "5"}});
  run(h5, 7.0);
  EXPECT_NEAR(h5.output("X"), 5 * 3.158e-4, 1e-15);
}

TEST(Valve4Way, FreeFunctionAgreesAndAllOutputsFeedThrough) {
  const ValveOpening o = valve_4way_opening(2.0, 3.158e-4, 10.0);
  EXPECT_NEAR(o.X, 6.316e-4, 1e-16);
  EXPECT_NEAR(o.Av, 6.316e-4 * 6.316e-4 * 0.7853981633974483, 1e-20);
  testing::BlockHarness h("Valve4Way");
  for (int out = 0; out < 6; ++out) EXPECT_TRUE(h.block().feeds_through(out, 0));
}

}  // namespace
}  // namespace blocksim::pneumatic
