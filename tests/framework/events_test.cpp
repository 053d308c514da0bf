// Zero-crossing events: located crossings against analytic times, modes switching at
// them, resets, the chattering guard, HitCrossing and detection turned off.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace events_test {

using ::testing::HasSubstr;

std::vector<ZeroCrossingEvent> events_of(const SimulationResult& r, const std::string& block) {
  std::vector<ZeroCrossingEvent> out;
  for (const auto& e : r.events)
    if (e.block == block) out.push_back(e);
  return out;
}

class EventsPerSolver : public ::testing::TestWithParam<std::string> {
 protected:
  SimulationOptions options(double t_end, double interval = 1e-2) const {
    SimulationOptions o;
    o.t_end = t_end;
    o.output_interval = interval;
    o.solver.method = parse_choice<SolverMethod>(GetParam());
    o.solver.rtol = 1e-8;
    o.solver.fixed_step = 1e-3;
    return o;
  }
};

// A ball dropped from h0 onto the floor, restitution e: v = Integrator reset (falling)
// by the height, to -e*v. Bounce k (k >= 1) at t_k = t_1 (1 + 2 (e + ... + e^(k-1))),
// t_1 = sqrt(2 h0 / g).
TEST_P(EventsPerSolver, BouncingBallBouncesAtTheAnalyticTimes) {
  const double h0 = 1.0, g = 9.81, e = 0.8;
  Diagram d("ball");
  d.add("Constant", "gravity", {{"value", "-9.81"}});
  d.add("Integrator", "v", {{"reset", "falling"}});
  d.add("Integrator", "h", {{"x0", "1"}});
  d.add("Gain", "restitution", {{"K", "-0.8"}});
  d.connect("gravity", "v.u");
  d.connect("h", "v.reset");
  d.connect("restitution", "v.x0");
  d.connect("v", "restitution.u");
  d.connect("v", "h.u");
  d.log("h", "h");
  d.log("v", "v");
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(3.5));
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_TRUE(r.warnings.empty());

  const double t1 = std::sqrt(2 * h0 / g);
  std::vector<double> expected;
  for (double t = t1, step = 2 * e * t1; t < 3.5; t += step, step *= e) expected.push_back(t);
  auto bounces = events_of(r, "v");
  ASSERT_EQ(bounces.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(bounces[k].surface, "reset");
    EXPECT_EQ(bounces[k].direction, -1);
    EXPECT_NEAR(bounces[k].time, expected[k], 1e-6) << "bounce " << k + 1;
  }
  // The ball never goes through the floor, and leaves it at e times the impact speed.
  std::vector<double> h = r.column("h"), v = r.column("v"), t = r.column("time");
  for (size_t i = 0; i < h.size(); ++i) EXPECT_GT(h[i], -1e-9) << "t = " << t[i];
  const size_t after_first = static_cast<size_t>(std::ceil(t1 / 1e-2));
  const double v_after = g * t1 * e - g * (t[after_first] - t1);
  EXPECT_NEAR(v[after_first], v_after, 1e-6);
}

// Relay oscillator: x' = relay(-x), relay on at -x >= 0.5 (output +2), off at -x <= -0.5
// (output -2). x runs between -0.5 and 0.5 at slope 2: period 4*0.5/2 = 1 s, the
// first switch at 0.25 s, then every 0.5 s.
TEST_P(EventsPerSolver, RelayOscillatorHasTheKnownPeriod) {
  Diagram d("relay_oscillator");
  d.add("Integrator", "x");
  d.add("Gain", "neg", {{"K", "-1"}});
  d.add("Relay", "relay", {{"on_point", "0.5"}, {"off_point", "-0.5"}, {"on_value", "2"}, {"off_value", "-2"}});
  d.connect("x", "neg.u");
  d.connect("neg", "relay.u");
  d.connect("relay", "x.u");
  d.log("x", "x");
  d.log("relay", "y");
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(5.0));
  ASSERT_FALSE(r.failure) << *r.failure;
  auto switches = events_of(r, "relay");
  ASSERT_EQ(switches.size(), 10u);
  for (size_t k = 0; k < switches.size(); ++k) {
    EXPECT_NEAR(switches[k].time, 0.25 + 0.5 * static_cast<double>(k), 1e-9);
    // Off, the surface u - on_point rises to 0; on, u - off_point falls to 0.
    EXPECT_EQ(switches[k].direction, k % 2 == 0 ? 1 : -1);
  }
  // Period from the event log: every other switch.
  EXPECT_NEAR(switches[9].time - switches[7].time, 1.0, 1e-9);
  for (double x : r.column("x")) {
    EXPECT_LE(x, 0.5 + 1e-9);
    EXPECT_GE(x, -0.5 - 1e-9);
  }
}

// 2 sin(2 pi t) through Saturation [-1, 1]: it enters the upper limit where
// sin = 1/2 at t = 1/12, leaves it at 5/12, enters the lower one at 7/12, leaves at 11/12.
std::unique_ptr<CompiledModel> saturated_sine() {
  Diagram d("saturated_sine");
  d.add("Sine", "u", {{"amplitude", "2"}, {"frequency", "1"}});
  d.add("Saturation", "sat", {{"lower", "-1"}, {"upper", "1"}});
  d.add("Integrator", "area");
  d.connect("u.y", "sat.u");
  d.connect("sat", "area.u");
  d.log("u.y", "u");
  d.log("sat", "y");
  d.log("area", "area");
  return compile(std::move(d));
}

TEST_P(EventsPerSolver, SaturationHitsAndLeavesItsLimitsAtTheAnalyticTimes) {
  auto model = saturated_sine();
  SimulationResult r = simulate(*model, options(1.0, 1e-3));
  ASSERT_FALSE(r.failure) << *r.failure;
  auto ev = events_of(r, "sat");
  ASSERT_EQ(ev.size(), 4u);
  const double expected[] = {1.0 / 12, 5.0 / 12, 7.0 / 12, 11.0 / 12};
  const char* surface[] = {"upper", "upper", "lower", "lower"};
  const int direction[] = {1, -1, -1, 1};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(ev[k].time, expected[k], 1e-9) << k;
    EXPECT_EQ(ev[k].surface, surface[k]);
    EXPECT_EQ(ev[k].direction, direction[k]);
  }
  // Sampled, the output is exactly the clamp (the mode matches the signal there).
  std::vector<double> u = r.column("u"), y = r.column("y"), area = r.column("area");
  for (size_t i = 0; i < u.size(); ++i) EXPECT_EQ(y[i], std::clamp(u[i], -1.0, 1.0));
  // The integral of the clipped sine over one period is 0; over the first half it is
  // 2 * (int_0^{1/12} 2 sin(2 pi t) dt) + (1/3) * 1 = 2 (1 - cos(pi/6)) / pi + 1/3.
  const double half = 2 * (1 - std::cos(std::numbers::pi / 6)) / std::numbers::pi + 1.0 / 3;
  EXPECT_NEAR(area[500], half, GetParam() == "rk4" ? 1e-9 : 1e-6);
  EXPECT_NEAR(area.back(), 0.0, GetParam() == "rk4" ? 1e-9 : 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Solvers, EventsPerSolver, ::testing::Values("cvode-bdf", "cvode-adams", "rk4"));

TEST(ZeroCrossing, OffGivesTheSameSignalsWithoutEvents) {
  auto model = saturated_sine();
  SimulationOptions o;
  o.t_end = 1.0;
  o.solver.rtol = 1e-8;
  SimulationResult on = simulate(*model, o);
  o.zero_crossing = false;
  SimulationResult off = simulate(*model, o);
  ASSERT_FALSE(on.failure);
  ASSERT_FALSE(off.failure);
  EXPECT_EQ(on.events.size(), 4u);
  EXPECT_TRUE(off.events.empty());
  EXPECT_EQ(on.stats.restarts, 4);
  EXPECT_EQ(off.stats.restarts, 0);
  std::vector<double> u = off.column("u"), y = off.column("y"), a_on = on.column("area"), a_off = off.column("area");
  for (size_t i = 0; i < u.size(); ++i) {
    EXPECT_EQ(y[i], std::clamp(u[i], -1.0, 1.0));
    EXPECT_NEAR(a_on[i], a_off[i], 1e-5);
  }
}

// x' = -sign(x) from x = 1 reaches 0 at t = 1 and then chatters (a sliding mode): each
// crossing flips the mode, which sends x straight back. The guard suspends Sign's
// detection; Sign then follows x, and the solver crawls along the discontinuity as it
// would without events, so the run stops soon after.
TEST(ZeroCrossing, ChatteringGuardSuspendsTheBlockWithAWarning) {
  Diagram d("sliding");
  d.add("Integrator", "x", {{"x0", "1"}});
  d.add("Sign", "s");
  d.add("Gain", "neg", {{"K", "-1"}});
  d.connect("x", "s.u");
  d.connect("s", "neg.u");
  d.connect("neg", "x.u");
  d.log("x", "x");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = 1.0001;
  o.output_interval = 1e-4;
  o.max_consecutive_crossings = 20;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], HasSubstr("'s'"));
  EXPECT_THAT(r.warnings[0], HasSubstr("suspended at t = 1"));
  EXPECT_THAT(r.warnings[0], HasSubstr("chattering"));
  EXPECT_EQ(r.events.size(), 20u);
  EXPECT_NEAR(r.events.front().time, 1.0, 1e-6);
  EXPECT_NEAR(r.events.back().time, 1.0, 1e-6);
  EXPECT_NEAR(r.column("x").back(), 0.0, 1e-4);
}

TEST(ZeroCrossing, HitCrossingCountsCrossingsInItsDirection) {
  Diagram d("hits");
  d.add("Sine", "u");
  d.add("HitCrossing", "rising", {{"offset", "0.5"}, {"direction", "rising"}});
  d.add("HitCrossing", "any", {{"offset", "0.5"}});
  d.add("Integrator", "x");  // a state, so there is something to integrate
  d.connect("u.y", "rising.u");
  d.connect("u.y", "any.u");
  d.connect("u.y", "x.u");
  d.log("rising", "n_rising");
  d.log("any", "n_any");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = 2.5;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  auto rising = events_of(r, "rising");
  ASSERT_EQ(rising.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(rising[k].time, 1.0 / 12 + static_cast<double>(k), 1e-9);
    EXPECT_EQ(rising[k].surface, "level");
    EXPECT_EQ(rising[k].direction, 1);
  }
  EXPECT_EQ(events_of(r, "any").size(), 6u);  // also falling at 5/12, 17/12 and 29/12
  EXPECT_EQ(r.column("n_rising").back(), 3.0);
  EXPECT_EQ(r.column("n_any").back(), 6.0);
  // The count steps at the crossing: the output time right after 1/12 already has it.
  std::vector<double> t = r.column("time"), n = r.column("n_rising");
  for (size_t i = 0; i < t.size(); ++i) EXPECT_EQ(n[i], t[i] < 1.0 / 12 ? 0.0 : t[i] < 13.0 / 12 ? 1.0 : n[i]);
}

// A Step that jumps across a Saturation limit changes its mode at the restart, with
// no root to locate; the jump is logged as an event of the surface it crossed.
TEST(ZeroCrossing, JumpAcrossALimitAtADiscontinuityIsAnEvent) {
  Diagram d("jump");
  d.add("Step", "u", {{"time", "0.5"}, {"initial", "0"}, {"final", "3"}});
  d.add("Saturation", "sat", {{"lower", "-1"}, {"upper", "1"}});
  d.add("Integrator", "x");
  d.connect("u.y", "sat.u");
  d.connect("sat", "x.u");
  d.log("sat", "y");
  d.log("x", "x");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = 1.0;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].time, 0.5);
  EXPECT_EQ(r.events[0].surface, "upper");
  EXPECT_EQ(r.events[0].direction, 1);
  EXPECT_EQ(r.column("y")[500], 1.0);
  EXPECT_NEAR(r.column("x").back(), 0.5, 1e-9);
}

// A surface exactly zero at the start (or at a restart) is never reported leaving
// zero: the mode must already be the side it goes to. x' = 1 from x = 0 into Sign:
// sign(x) = 1 from the first instant on, not 0 until something notices.
TEST(ZeroCrossing, SurfaceZeroAtTheStartTakesTheSideItMovesTo) {
  Diagram d("from_zero");
  d.add("Constant", "one", {{"value", "1"}});
  d.add("Integrator", "x");
  d.add("Sign", "s");
  d.add("Integrator", "area");
  d.connect("one", "x.u");
  d.connect("x", "s.u");
  d.connect("s", "area.u");
  d.log("s", "s");
  d.log("area", "area");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = 1;
  o.output_interval = 0.1;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(r.mode_repairs, 0);
  EXPECT_TRUE(r.events.empty());
  std::vector<double> sign = r.column("s");
  // Rows at an instant show the values just after it, t = 0 included: the mode of
  // the interval that starts there.
  for (size_t i = 0; i < sign.size(); ++i) EXPECT_EQ(sign[i], 1.0);
  EXPECT_NEAR(r.column("area").back(), 1.0, 1e-9);
}

// The loop's safety net: a mode that its signal has left without a reported crossing
// is stale, and asking does not change it.
TEST(ZeroCrossing, StaleModesAreFound) {
  auto model = saturated_sine();
  model->set_zero_crossing_detection(true);
  std::vector<double> x = model->initial_states(0);
  model->compute_outputs(0.25, x.data());  // u = 2 > 1 with the mode still linear
  EXPECT_TRUE(model->modes_stale(0.25, x.data()));
  EXPECT_TRUE(model->modes_stale(0.25, x.data()));  // still: the modes were kept
  EXPECT_EQ(model->signal({1, 0})[0], 2.0);          // so the output is still u
  ASSERT_TRUE(model->settle_instant(0.25, x.data(), 10));
  EXPECT_EQ(model->signal({1, 0})[0], 1.0);
  EXPECT_FALSE(model->modes_stale(0.25, x.data()));
  model->set_zero_crossing_detection(false);
}

}  // namespace
}  // namespace blocksim
