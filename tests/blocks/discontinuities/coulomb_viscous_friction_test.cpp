#include "blocks/discontinuities/coulomb_viscous_friction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/testing/block_harness.h"
#include "tests/blocks/simulate_diagram.h"
#include "framework/testing/partials_check.h"

namespace blocksim::blocks {
namespace coulomb_viscous_friction_test {

TEST(CoulombViscousFriction, IsSignTimesCoulombPlusViscous) {
  testing::BlockHarness h("CoulombViscousFriction", {{"Fc", "2"}, {"Fv", "0.5"}});
  h.set_input("u", std::vector{-4.0, 0.0, 3.0});
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-4.0, 0.0, 3.5}));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
}

TEST(CoulombViscousFriction, TheSignFollowsTheCrossingDirection) {
  testing::BlockHarness h("CoulombViscousFriction", {{"Fc", "2"}, {"Fv", "0"}});
  h.set_follow_modes(false);
  h.set_input("u", 1e-17);  // on the surface up to rounding, falling
  h.set_crossing("zero", -1);
  h.update_modes(0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("sign"), -1);
}

// A mass pushed by a constant 3 N against Fc = 1 N, Fv = 2 N s/m from v0 = -2 m/s:
// m v' = 3 + Fc - Fv v while v < 0 (friction helps), m v' = 3 - Fc - Fv v after.
// With m = 1: v = 2 - 4 e^{-2t} until v = 0 at t1 = ln(2)/2, then v = 1 - e^{-2(t-t1)}.
TEST(CoulombViscousFriction, MassThroughZeroVelocityIsAnalytic) {
  Diagram d("cvf");
  d.add("Constant", "push", {{"value", "3"}});
  d.add("CoulombViscousFriction", "friction", {{"Fc", "1"}, {"Fv", "2"}});
  d.add("Sum", "net", {{"signs", "+-"}});
  d.add("Integrator", "v", {{"x0", "-2"}});
  d.connect("push", "net.in1");
  d.connect("friction", "net.in2");
  d.connect("net", "v.u");
  d.connect("v", "friction.u");
  d.log("v", "v");
  SimulationResult r = test_support::simulate_diagram(std::move(d), 2, 0.02);
  ASSERT_FALSE(r.failure);
  const double t1 = std::log(2.0) / 2;
  const std::vector<double> t = r.column("time"), v = r.column("v");
  for (size_t i = 0; i < t.size(); ++i) {
    const double want = t[i] < t1 ? 2 - 4 * std::exp(-2 * t[i]) : 1 - std::exp(-2 * (t[i] - t1));
    EXPECT_NEAR(v[i], want, 1e-6) << t[i];
  }
}

}  // namespace
}  // namespace blocksim::blocks
