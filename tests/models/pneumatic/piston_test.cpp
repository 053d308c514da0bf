#include "models/pneumatic/piston.h"

#include <gtest/gtest.h>

#include "framework/error.h"
#include "framework/testing/block_harness.h"

namespace blocksim::pneumatic {
namespace piston_test {

constexpr double kAA = 0.00017671458676442585;  // pi*0.015^2/4

struct Rates {
  double dx, dv;
};

Rates rates(testing::BlockHarness& h, double PA, double PB, double Ff, double FL) {
  h.set_input("PA", PA);
  h.set_input("PB", PB);
  h.set_input("Ff", Ff);
  h.set_input("FL", FL);
  h.derivatives(0.0);
  return {h.derivative("x"), h.derivative("v")};
}

TEST(Piston, AmbientOnBothSidesGivesNoForce) {
  testing::BlockHarness h("Piston");
  EXPECT_EQ(h.state("x"), 0.25);
  EXPECT_EQ(h.state("v"), 0.0);
  const Rates r = rates(h, 1e5, 1e5, 0.0, 0.0);
  EXPECT_EQ(r.dx, 0.0);
  EXPECT_NEAR(r.dv, 0.0, 1e-12);
}

TEST(Piston, AccelerationByHand) {
  // PA*AA - PB*(AA - Ar) - Pa*Ar = (PA - PB)*AA when PB = Pa:
  // (4e5*AA - 3 - 10) / (2.5 + 0.15) = 21.768239511611 m/s^2
  testing::BlockHarness h("Piston");
  h.set_state("v", 0.3);
  const Rates r = rates(h, 5e5, 1e5, 3.0, 10.0);
  EXPECT_EQ(r.dx, 0.3);
  EXPECT_NEAR(r.dv, 21.76823951161145, 1e-10);
  // Rod side pressurised, PA = Pa: F = Pa*AA - PB*AB - Pa*Ar = -(PB - Pa)*AB.
  const Rates back = rates(h, 1e5, 3e5, 0.0, 0.0);
  EXPECT_NEAR(back.dv, -2e5 * 0.0001484402528821177 / 2.65, 1e-10);
}

TEST(Piston, EndStopsAreZeroInsideTheStroke) {
  for (double x : {0.0, 1e-6, 0.25, 0.5 - 1e-6, 0.5})
    for (double v : {-2.0, 0.0, 2.0}) EXPECT_EQ(end_stop_force(x, v, 0.5, 1e6, 3e3), 0.0);
}

TEST(Piston, EndStopsPushButNeverPull) {
  // Retracted stop, 1 mm in: 1e6 * 1e-3 = 1000 N, plus damping while moving in.
  EXPECT_NEAR(end_stop_force(-1e-3, 0.0, 0.5, 1e6, 3e3), 1000.0, 1e-9);
  EXPECT_NEAR(end_stop_force(-1e-3, -0.1, 0.5, 1e6, 3e3), 1300.0, 1e-9);
  EXPECT_NEAR(end_stop_force(-1e-3, 0.1, 0.5, 1e6, 3e3), 700.0, 1e-9);
  // Leaving fast: the damper would pull (1000 - 3000 N); the stop lets go instead.
  EXPECT_EQ(end_stop_force(-1e-3, 1.0, 0.5, 1e6, 3e3), 0.0);
  // Extended stop, mirrored.
  EXPECT_NEAR(end_stop_force(0.501, 0.0, 0.5, 1e6, 3e3), -1000.0, 1e-9);
  EXPECT_NEAR(end_stop_force(0.501, 0.1, 0.5, 1e6, 3e3), -1300.0, 1e-9);
  EXPECT_EQ(end_stop_force(0.501, -1.0, 0.5, 1e6, 3e3), 0.0);
}

TEST(Piston, EndStopEntersTheBalanceAndTheOutput) {
  testing::BlockHarness h("Piston");
  h.set_state("x", -2e-3);
  h.set_state("v", -0.05);
  const Rates r = rates(h, 1e5, 1e5, 0.0, 0.0);
  // Fstop = 2000 + 150 N
  EXPECT_NEAR(h.output("Fstop"), 2150.0, 1e-9);
  EXPECT_NEAR(r.dv, 2150.0 / 2.65, 1e-9);
  EXPECT_EQ(h.output("x"), -2e-3);
  EXPECT_EQ(h.output("v"), -0.05);
}

TEST(Piston, OutputsComeFromStatesOnly) {
  testing::BlockHarness h("Piston");
  const Block& b = h.block();
  for (int out = 0; out < 3; ++out)
    for (int in = 0; in < 4; ++in) EXPECT_FALSE(b.feeds_through(out, in));
  EXPECT_EQ(b.states().at(0).nominal, 0.1);
  EXPECT_EQ(b.states().at(1).nominal, 0.1);
}

TEST(Piston, GeometryAndParameterChecks) {
  const PistonGeometry g = piston_geometry(0.015, 0.006);
  EXPECT_NEAR(g.AA, kAA, 1e-19);
  EXPECT_NEAR(g.Ar, 2.827433388230814e-05, 1e-19);
  EXPECT_NEAR(g.AB, 0.0001484402528821177, 1e-19);
  try {
    testing::BlockHarness h("Piston", {{"drod", "0.015"}});
    FAIL() << "drod = d accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.param(), "drod");
  }
  try {
    testing::BlockHarness h("Piston", {{"x0", "0.6"}});
    FAIL() << "x0 beyond L accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.param(), "x0");
  }
}

}  // namespace
}  // namespace blocksim::pneumatic
