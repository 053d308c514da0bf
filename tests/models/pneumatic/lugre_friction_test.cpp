#include "models/pneumatic/lugre_friction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/error.h"
#include "framework/testing/block_harness.h"

namespace blocksim::pneumatic {
namespace lugre_friction_test {

// MODEL.md 1.5 eq. 17 with the canonical parameters, written out independently.
double steady_friction(double v) {
  const double g = 4.0 + (6.0 - 4.0) * std::exp(-(v / 0.01) * (v / 0.01));
  return (v > 0 ? g : -g) + 10.0 * v;
}

// Integrates z at constant v with classical RK4 through the harness, then returns Ff.
double friction_after_settling(double v) {
  testing::BlockHarness h("LuGreFriction");
  h.set_input("v", v);
  const double g = 4.0 + 2.0 * std::exp(-(v / 0.01) * (v / 0.01));
  const double rate = 1e5 * std::abs(v) / g;  // the z equation's decay rate [1/s]
  const double dt = 0.1 / rate;               // RK4 is accurate to ~1e-7 per step here
  const int steps = 400;                      // 40 time constants: e^-40 is nothing
  double& z = h.states().at(0);
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double z0 = z;
    const double k1 = h.derivatives(t)[0];
    z = z0 + 0.5 * dt * k1;
    const double k2 = h.derivatives(t + 0.5 * dt)[0];
    z = z0 + 0.5 * dt * k2;
    const double k3 = h.derivatives(t + 0.5 * dt)[0];
    z = z0 + dt * k3;
    const double k4 = h.derivatives(t + dt)[0];
    z = z0 + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += dt;
  }
  h.compute_outputs(t);
  return h.output("Ff");
}

TEST(LuGreFriction, ConvergesToTheSteadyStateCurve) {
  for (double v : {0.1, -0.1, 0.01, -0.01, 0.003, -0.02, 0.5, -1.0}) {
    const double expected = steady_friction(v);
    EXPECT_NEAR(friction_after_settling(v), expected, 1e-6 * std::abs(expected)) << v;
  }
  // One value by hand: v = vs = 0.01 m/s, g = 4 + 2/e, Ff = g + 0.1 N.
  EXPECT_NEAR(friction_after_settling(0.01), 4.835758882342884, 5e-6);
}

TEST(LuGreFriction, BristlesFollowVelocityFromRest) {
  testing::BlockHarness h("LuGreFriction");
  EXPECT_EQ(h.state("z"), 0.0);
  EXPECT_EQ(h.block().states().at(0).nominal, 1e-5);
  h.set_input("v", 0.05);
  EXPECT_EQ(h.derivatives(0.0).at(0), 0.05);
  // Ff = sigma1*dz/dt + B*v at z = 0: 500*0.05 + 10*0.05
  EXPECT_NEAR(h.output("Ff"), 25.5, 1e-12);
  h.set_input("v", -0.2);
  EXPECT_EQ(h.derivatives(0.0).at(0), -0.2);
}

TEST(LuGreFriction, DeflectionByHand) {
  const LuGreConstants c{1e5, 500, 10, 4, 6, 0.01};
  // v = 0.02, z = 2e-5: g = 4 + 2*exp(-4); dz = 0.02 - 1e5*0.02*2e-5/g
  const double g = 4.036631277777468;
  EXPECT_NEAR(lugre_stribeck(0.02, c), g, 1e-12);
  EXPECT_NEAR(lugre_z_rate(0.02, 2e-5, c), 0.02 - 0.04 / g, 1e-15);
  EXPECT_NEAR(lugre_force(0.02, 2e-5, c), 2.0 + 500 * (0.02 - 0.04 / g) + 0.2, 1e-12);
  // At rest the bristles hold their deflection: static spring force only.
  EXPECT_EQ(lugre_z_rate(0.0, 3e-5, c), 0.0);
  EXPECT_NEAR(lugre_force(0.0, 3e-5, c), 3.0, 1e-12);
}

TEST(LuGreFriction, FeedthroughAndChecks) {
  testing::BlockHarness h("LuGreFriction");
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  try {
    testing::BlockHarness bad("LuGreFriction", {{"Fs", "3"}});
    FAIL() << "Fs < Fc accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.param(), "Fs");
  }
}

}  // namespace
}  // namespace blocksim::pneumatic
