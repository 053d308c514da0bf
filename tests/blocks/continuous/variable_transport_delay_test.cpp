#include "blocks/continuous/variable_transport_delay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/blocks/rejects_param.h"
#include "tests/blocks/simulate_diagram.h"

namespace blocksim::blocks {
namespace variable_transport_delay_test {

// u = t^2 delayed by tau(t) = 0.5 + 0.25 sin t: y = (t - tau)^2 once t - tau >= 0,
// y0 = -1 before. A cubic reproduces t^2, so the history adds no error at all.
TEST(VariableTransportDelay, ASinusoidalDelayOfAParabolaIsAnalytic) {
  Diagram d("vtd");
  d.add("Clock", "clock");
  d.add("Fcn", "square", {{"expr", "u^2"}});
  d.add("Sine", "wobble", {{"amplitude", "0.25"}, {"frequency", "0.15915494309189535"}, {"bias", "0.5"}});
  d.add("VariableTransportDelay", "d", {{"max_delay", "1"}, {"y0", "-1"}});
  d.add("Integrator", "area");  // states, so that the solver steps
  d.connect("clock", "square.u");
  d.connect("square", "d.u");
  d.connect("wobble.y", "d.tau");
  d.connect("d", "area.u");
  d.log("d", "y");
  d.log("wobble.y", "tau");
  const SimulationResult r = test_support::simulate_diagram(std::move(d), 6, 0.01);
  const auto t = r.column("time"), y = r.column("y"), tau = r.column("tau");
  for (size_t k = 0; k < t.size(); ++k) {
    ASSERT_NEAR(tau[k], 0.5 + 0.25 * std::sin(t[k]), 1e-12);
    const double at = t[k] - tau[k];
    const double want = at < 0 ? -1.0 : at * at;
    EXPECT_NEAR(y[k], want, 1e-9) << "t = " << t[k];
  }
}

// tau outside [0, max_delay] is clamped: below 0 it reads the newest past (here u
// itself, extrapolated over the last step, exact for a parabola), above max_delay
// it reads max_delay back.
TEST(VariableTransportDelay, TheDelayIsClampedToZeroAndMaxDelay) {
  for (const auto& [tau, d_used] : {std::pair{-2.0, 0.0}, std::pair{5.0, 0.75}}) {
    Diagram d("clamp");
    d.add("Clock", "clock");
    d.add("Fcn", "square", {{"expr", "u^2"}});
    d.add("Constant", "tau", {{"value", std::to_string(tau)}});
    d.add("VariableTransportDelay", "d", {{"max_delay", "0.75"}});
    d.add("Integrator", "area");
    d.connect("clock", "square.u");
    d.connect("square", "d.u");
    d.connect("tau", "d.tau");
    d.connect("d", "area.u");
    d.log("d", "y");
    const SimulationResult r = test_support::simulate_diagram(std::move(d), 3, 0.05);
    const auto t = r.column("time"), y = r.column("y");
    for (size_t k = 0; k < t.size(); ++k) {
      const double at = t[k] - d_used;
      EXPECT_NEAR(y[k], at < 0 ? 0.0 : at * at, 1e-8) << "tau " << tau << ", t = " << t[k];
    }
  }
}

TEST(VariableTransportDelay, RejectsANonPositiveMaxDelay) {
  EXPECT_TRUE(test_support::rejects_param("VariableTransportDelay", {{"max_delay", "0"}}, "max_delay", "> 0|positive"));
}

}  // namespace
}  // namespace blocksim::blocks
