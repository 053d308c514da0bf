#include "models/pneumatic/proportional_valve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/simulate_diagram.h"

namespace blocksim::pneumatic {
namespace proportional_valve_test {

TEST(ProportionalValve, SpoolIsASecondOrderSystem) {
  testing::BlockHarness h("ProportionalValve", {{"Cv", "1e-4"}, {"umax", "10"}, {"wn", "100"}, {"zeta", "0.5"}});
  h.set_input("u", 4.0);
  h.states() = {1e-4, 0.02};
  const std::vector<double> dx = h.derivatives(0);
  EXPECT_DOUBLE_EQ(dx[0], 0.02);
  EXPECT_NEAR(dx[1], 1e4 * (4e-4 - 1e-4) - 2 * 0.5 * 100 * 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(h.output("s"), 1e-4 / 1e-3);
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  h.set_input("u", 30.0);  // saturated at umax
  EXPECT_NEAR(h.derivatives(0)[1], 1e4 * (1e-3 - 1e-4) - 100 * 0.02, 1e-12);
}

// Underdamped step response: X = Cv u (1 - e^{-zeta wn t} (cos wd t + zeta/sqrt(1-zeta^2) sin wd t)).
TEST(ProportionalValve, StepResponseIsTheAnalyticSecondOrderOne) {
  Diagram d("spool");
  d.add("Constant", "u", {{"value", "5"}});
  d.add("ProportionalValve", "valve", {{"Cv", "3e-4"}, {"wn", "600"}, {"zeta", "0.3"}});
  d.connect("u", "valve.u");
  d.log("valve.X", "X");
  SimulationResult r = test_support::simulate_diagram(std::move(d), 0.03, 1e-4, 1e-10);
  ASSERT_FALSE(r.failure);
  const double zeta = 0.3, wn = 600, wd = wn * std::sqrt(1 - zeta * zeta), x_final = 3e-4 * 5;
  const std::vector<double> t = r.column("time"), x = r.column("X");
  for (size_t i = 0; i < t.size(); ++i) {
    const double want =
        x_final * (1 - std::exp(-zeta * wn * t[i]) * (std::cos(wd * t[i]) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t[i])));
    EXPECT_NEAR(x[i], want, 1e-8) << t[i];
  }
}

}  // namespace
}  // namespace blocksim::pneumatic
