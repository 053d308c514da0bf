// PneumaticLine (Richer & Hurmuzlu 2000, the tube model): mdot_out(t) = phi(P(t))
// mdot_in(t - tau), checked against the closed form computed here from the paper's
// formulas, in runs where the delay is the engine's history (a step, a sine from
// states with a pressure that moves), alone in a harness, and beside an algebraic
// loop (which IDA would need and cannot serve).
#include "models/pneumatic/pneumatic_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "framework/error.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/model/param_binding.h"
#include "framework/registry.h"
#include "framework/simulation/simulation.h"
#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim::pneumatic {
namespace pneumatic_line_test {

// The tube model's closed form for the default air (k 1.4, R 287, T 293.15, mu
// 1.81e-5), written out from the paper, not through the block.
struct LineClosedForm {
  double l = 0.5, D = 4e-3;
  double c() const { return std::sqrt(1.4 * 287 * 293.15); }
  double tau() const { return l / c(); }
  double phi(double P) const { return std::exp(-(32 * 1.81e-5 / (D * D)) * 287 * 293.15 * l / (2 * P * c())); }
};

TEST(PneumaticLine, DelayAndAttenuationFollowTheTubeModel) {
  const BlockType& t = Registry::instance().get("PneumaticLine");
  PneumaticLine line(bind_params(t.schema, {{"l", "2"}, {"D", "3e-3"}}, NameLookup{}));
  const LineClosedForm tube{2, 3e-3};
  EXPECT_NEAR(line.delay(), 2 / 343.202, 1e-8);  // c = 343.2 m/s for air at 20 C
  EXPECT_NEAR(line.delay(), tube.tau(), 1e-15);
  EXPECT_NEAR(line.attenuation(3e5), tube.phi(3e5), 1e-15);
  EXPECT_LT(line.attenuation(2e5), line.attenuation(6e5));  // friction matters more at low pressure
  EXPECT_EQ(line.attenuation(0), 0.0);                       // the limit P -> 0+
  EXPECT_EQ(line.attenuation(-1e5), 0.0);
}

// Alone (no recorded past), the valve end reads y0 whatever mdot_in is now: the
// output depends on P directly and on mdot_in only through its past.
TEST(PneumaticLine, WithoutAPastTheValveEndIsY0AndOnlyPFeedsThrough) {
  testing::BlockHarness h("PneumaticLine", {{"y0", "1.5e-3"}});
  h.set_input("mdot_in", 4e-3);
  h.set_input("P", 4e5);
  h.compute_outputs(0.7);
  EXPECT_NEAR(h.output("mdot"), LineClosedForm{}.phi(4e5) * 1.5e-3, 1e-18);
  EXPECT_FALSE(h.block().feeds_through(0, 0)) << "mdot_in";
  EXPECT_TRUE(h.block().feeds_through(0, 1)) << "P";
  EXPECT_TRUE(h.states().empty());
  EXPECT_TRUE(testing::partials_mismatches(h, 0.7).empty());
  // The breaking points t0 + k tau, k = 1..5, as TransportDelay's.
  const double tau = LineClosedForm{}.tau();
  const std::vector<double> stops = h.discontinuities(0, 1);
  ASSERT_EQ(stops.size(), 5u);
  for (int k = 1; k <= 5; ++k) EXPECT_NEAR(stops[k - 1], k * tau, 1e-15);
}

SimulationOptions line_run_options(double t_end, double dt, double rtol) {
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = dt;
  o.solver.rtol = rtol;
  return o;
}

// A step of 2 g/s at 10 ms reaches the chamber end exactly tau later (a stop: the
// integral of the flow is phi 2e-3 (t - 0.01 - tau) with no smeared corner), not
// spread as a lag would (which has 63 % at tau after the step).
TEST(PneumaticLine, AStepArrivesTauLaterAttenuated) {
  Diagram d("line_step");
  d.add("Step", "valve", {{"time", "0.01"}, {"final", "2e-3"}});
  d.add("Constant", "chamber", {{"value", "3e5"}});
  d.add("PneumaticLine", "line");
  d.add("Integrator", "mass");
  d.connect("valve", "line.mdot_in");
  d.connect("chamber", "line.P");
  d.connect("line", "mass.u");
  d.log("line", "mdot");
  d.log("mass", "mass");
  auto model = compile(std::move(d));
  const SimulationResult r = simulate(*model, line_run_options(0.02, 1e-4, 1e-8));
  ASSERT_FALSE(r.failure) << *r.failure;
  const LineClosedForm tube;
  const double arrives = 0.01 + tube.tau(), phi = tube.phi(3e5);
  const auto t = r.column("time"), mdot = r.column("mdot"), mass = r.column("mass");
  int after = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (std::abs(t[k] - arrives) < 1e-9) continue;
    EXPECT_NEAR(mdot[k], t[k] < arrives ? 0.0 : phi * 2e-3, 1e-18) << "t = " << t[k];
    EXPECT_NEAR(mass[k], phi * 2e-3 * std::max(0.0, t[k] - arrives), 1e-13) << "t = " << t[k];
    after += t[k] > arrives;
  }
  EXPECT_GT(after, 50);
}

// mdot_in = A sin(w t) from two integrators (the solver steps on it, so the delay
// reads the dense output), P = 3 bar + 2 bar sin(2 pi 7 t): the chamber end is
// phi(P(t)) A sin(w (t - tau)), and phi(P(t)) y0 before t0 + tau, to the accuracy
// the solver reaches on sin(w t) itself.
TEST(PneumaticLine, ASineIsDelayedByTauAndScaledByPhiOfThePresentPressure) {
  const double w = 2 * std::numbers::pi * 50, amplitude = 2e-3, y0 = 1e-3;
  Diagram d("line_sine");
  d.add("Integrator", "s", {{"x0", "0"}});
  d.add("Integrator", "c", {{"x0", "1"}});
  d.add("Gain", "ws", {{"K", std::to_string(w)}});
  d.add("Gain", "minus_wc", {{"K", std::to_string(-w)}});
  d.add("Gain", "flow", {{"K", std::to_string(amplitude)}});
  d.add("Sine", "pressure", {{"amplitude", "2e5"}, {"frequency", "7"}, {"bias", "3e5"}});
  d.add("PneumaticLine", "line", {{"y0", std::to_string(y0)}});
  d.connect("c", "ws.u");
  d.connect("ws", "s.u");
  d.connect("s", "minus_wc.u");
  d.connect("minus_wc", "c.u");
  d.connect("s", "flow.u");
  d.connect("flow", "line.mdot_in");
  d.connect("pressure.y", "line.P");
  d.log("line", "mdot");
  d.log("pressure.y", "P");
  d.log("s", "s");
  auto model = compile(std::move(d));
  const double rtol = 1e-9;
  const SimulationResult r = simulate(*model, line_run_options(0.2, 1e-4, rtol));
  ASSERT_FALSE(r.failure) << *r.failure;
  const LineClosedForm tube;
  const double tau = tube.tau(), wrt = std::stod(std::to_string(w));  // the Gain's K as written
  const auto t = r.column("time"), mdot = r.column("mdot"), pressure = r.column("P"), state = r.column("s");
  double worst = 0, before = 0, state_error = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    state_error = std::max(state_error, std::abs(state[k] - std::sin(wrt * t[k])));
    const double P = 3e5 + 2e5 * std::sin(2 * std::numbers::pi * 7 * t[k]);
    ASSERT_NEAR(pressure[k], P, 1e-6);
    if (std::abs(t[k] - tau) < 1e-9) continue;
    const double valve_end = t[k] < tau ? y0 : amplitude * std::sin(wrt * (t[k] - tau));
    worst = std::max(worst, std::abs(mdot[k] - tube.phi(P) * valve_end));
    if (t[k] < tau) before = std::max(before, std::abs(mdot[k] - tube.phi(P) * y0));
  }
  EXPECT_LT(before, 1e-18);
  // The solver's own error on sin(w t) over ten periods (1.4e-6 at rtol 1e-9) is
  // all the line adds: its history is as accurate as the state it records. (A
  // first-order lag of the same mean delay, the line's model before, is off by
  // |1/(1 + j w tau) - e^(-j w tau)| = 9 % of A at w tau = 0.46.)
  EXPECT_LT(state_error, 1e-5);
  EXPECT_LT(worst, amplitude * (state_error + 50 * rtol));
}

// An algebraic loop through P (P = 3 bar - K mdot) makes the diagram need IDA, which
// does not report its steps: the same refusal, naming the line, as for TransportDelay.
TEST(PneumaticLine, AnAlgebraicLoopThroughTheLineIsRefusedNamingIt) {
  Diagram d("line_loop");
  d.add("Constant", "valve", {{"value", "1e-3"}});
  d.add("Constant", "supply", {{"value", "3e5"}});
  d.add("Gain", "drop", {{"K", "1e7"}});
  d.add("Sum", "pressure", {{"signs", "+-"}});
  d.add("PneumaticLine", "line");
  d.add("Integrator", "mass");
  d.connect("valve", "line.mdot_in");
  d.connect("supply", "pressure.in1");
  d.connect("line", "drop.u");
  d.connect("drop", "pressure.in2");
  d.connect("pressure.y", "line.P");
  d.connect("line", "mass.u");
  d.log("mass", "mass");
  auto model = compile(std::move(d));
  ASSERT_GT(model->num_algebraic(), 0);
  try {
    simulate(*model, line_run_options(0.01, 1e-3, 1e-6));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block 'line' (PneumaticLine) records a signal history, which needs a "
                                         "solver that reports its steps"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace blocksim::pneumatic
