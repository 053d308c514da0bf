#include "blocks/continuous/second_order_integrator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/testing/block_harness.h"
#include "tests/blocks/simulate_diagram.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace second_order_integrator_test {

TEST(SecondOrderIntegrator, FreeItIntegratesTwice) {
  testing::BlockHarness h("SecondOrderIntegrator", {{"x0", "1"}, {"v0", "2"}});
  h.set_input("u", -3.0);
  const std::vector<double> dx = h.derivatives(0);
  EXPECT_EQ(dx, (std::vector{2.0, -3.0}));
  EXPECT_DOUBLE_EQ(h.output("x"), 1.0);
  EXPECT_DOUBLE_EQ(h.output("v"), 2.0);
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
}

TEST(SecondOrderIntegrator, ArrivingAtALimitStopsAndHolds) {
  testing::BlockHarness h("SecondOrderIntegrator", {{"upper", "0.5"}});
  h.set_follow_modes(false);
  h.states() = {0.5, 0.7};
  h.set_input("u", 1.0);
  h.set_crossing("upper", 1);
  h.on_crossing(0);
  EXPECT_EQ(h.states(), (std::vector{0.5, 0.0}));
  h.update_modes(0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("limit"), 1);
  EXPECT_EQ(h.derivatives(0), (std::vector{0.0, 0.0}));
  h.clear_crossings();
  h.set_input("u", -1.0);  // turning away releases it
  h.update_modes(0);
  EXPECT_EQ(h.mode("limit"), 0);
}

// u = +1 from rest at 0, upper limit 0.5: x = t^2/2 reaches it at t = 1 and is held
// (v reset to 0); from t = 2 u = -1 releases it: x = 0.5 - (t - 2)^2 / 2, which reaches
// the lower limit -1 at t = 2 + sqrt(3).
TEST(SecondOrderIntegrator, SimulatedStopsAndReleaseAreAnalytic) {
  Diagram d("stops");
  d.add("Step", "u", {{"time", "2"}, {"initial", "1"}, {"final", "-1"}});
  d.add("SecondOrderIntegrator", "p", {{"upper", "0.5"}, {"lower", "-1"}});
  d.connect("u", "p.u");
  d.log("p.x", "x");
  d.log("p.v", "v");
  SimulationResult r = test_support::simulate_diagram(std::move(d), 5, 0.05);
  ASSERT_FALSE(r.failure);
  const std::vector<double> t = r.column("time"), x = r.column("x"), v = r.column("v");
  const double t_low = 2 + std::sqrt(3.0);
  for (size_t i = 0; i < t.size(); ++i) {
    const double want = t[i] < 1 ? t[i] * t[i] / 2 : t[i] < 2 ? 0.5 : t[i] < t_low ? 0.5 - (t[i] - 2) * (t[i] - 2) / 2 : -1.0;
    EXPECT_NEAR(x[i], want, 1e-6) << "t = " << t[i];
    const bool held = (t[i] > 1 && t[i] < 2) || t[i] > t_low + 1e-6;
    if (held) {
      EXPECT_EQ(v[i], 0.0) << "t = " << t[i];
    }
  }
}

TEST(SecondOrderIntegrator, RejectsAnEmptyRangeOrAStartOutsideIt) {
  EXPECT_TRUE(test_support::rejects_param("SecondOrderIntegrator", {{"lower", "1"}, {"upper", "1"}}, "lower", "below 'upper'"));
  EXPECT_TRUE(test_support::rejects_param("SecondOrderIntegrator", {{"x0", "2"}, {"upper", "1"}}, "x0", "outside"));
}

}  // namespace
}  // namespace blocksim::blocks
