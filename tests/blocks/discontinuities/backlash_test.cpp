#include "blocks/discontinuities/backlash.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/model/compiled_model.h"
#include "framework/simulation/simulation.h"
#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace backlash_test {

// The triangle wave u: 0 -> 1 on [0, 1], 1 -> -1 on [1, 3], -1 -> 0 on [3, 4], period 4,
// through a play of width 0.4 from y0 = 0, by hand:
//   [0, 0.2]    in the play, y = 0            (u - 0 <= 0.2)
//   [0.2, 1]    pushed up, y = u - 0.2 = t - 0.2
//   [1, 1.4]    u turns: held at 0.8 until u = 0.6
//   [1.4, 3]    pushed down, y = u + 0.2 = 2.2 - t
//   [3, 3.4]    held at -0.8 until u = -0.6
//   [3.4, 5]    pushed up, y = u - 0.2 = t - 4.2
//   [5, 5.4]    held at 0.8;  [5.4, 6] pushed down, y = 6.2 - t
double by_hand(double t) {
  if (t <= 0.2) return 0;
  if (t <= 1) return t - 0.2;
  if (t <= 1.4) return 0.8;
  if (t <= 3) return 2.2 - t;
  if (t <= 3.4) return -0.8;
  if (t <= 5) return t - 4.2;
  if (t <= 5.4) return 0.8;
  return 6.2 - t;
}

Diagram triangle_through_backlash() {
  Diagram d("backlash");
  d.add("RepeatingSequence", "u", {{"times", "0, 1, 3, 4"}, {"values", "0, 1, -1, 0"}});
  d.add("Backlash", "play", {{"width", "0.4"}, {"y0", "0"}});
  d.add("Integrator", "area");  // a state: the solver steps and locates the edges
  d.connect("u", "play.u");
  d.connect("play", "area.u");
  d.log("u", "u");
  d.log("play", "y");
  return d;
}

TEST(Backlash, ATriangleWaveGivesTheHandComputedOutput) {
  for (bool detect : {true, false}) {
    auto model = compile(triangle_through_backlash());
    SimulationOptions o;
    o.t_end = 6;
    o.output_interval = 0.01;
    o.solver.rtol = 1e-9;
    o.zero_crossing = detect;
    const SimulationResult r = simulate(*model, o);
    ASSERT_FALSE(r.failure) << *r.failure;
    const auto t = r.column("time"), y = r.column("y");
    for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(y[k], by_hand(t[k]), 1e-6) << "t = " << t[k];
    // Engaging at 0.2, 1.4, 3.4 and 5.4 are located crossings, and so are the releases
    // just after the corners 1, 3, 5.
    if (detect) {
      EXPECT_GE(r.events.size(), 4u);
    }
  }
}

TEST(Backlash, ModesFollowTheEdgesOfThePlay) {
  testing::BlockHarness h("Backlash", {{"width", "1"}, {"y0", "0.25"}});
  // Outside a run y_prev is y0 = 0.25.
  h.set_input("u", 0.5);  // gap 0.25 < 0.5: in the play
  h.compute_outputs(0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.25);
  EXPECT_EQ(h.mode("contact"), 0);
  h.set_input("u", 1.0);  // gap 0.75: pushed up
  h.compute_outputs(0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.5);
  EXPECT_EQ(h.mode("contact"), 1);
  h.set_input("u", -0.5);  // gap -0.75: pushed down
  h.compute_outputs(0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.0);
  EXPECT_EQ(h.mode("contact"), -1);
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
}

TEST(Backlash, RejectsANegativeWidth) {
  EXPECT_TRUE(test_support::rejects_param("Backlash", {{"width", "-0.1"}}, "width", ">= 0"));
}

}  // namespace
}  // namespace blocksim::blocks
