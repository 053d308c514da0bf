// The engine's signal histories (framework/simulation/history_recorder.h) through
// TransportDelay runs with analytic answers: a delayed sine, the delay-differential
// equation x' = -x(t - 1) against the method of steps, bounded memory on long runs,
// delays shorter than the solver would step, restarts, and the solvers that cannot
// serve a history.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/simulation.h"
#include "framework/simulation/simulator.h"

namespace blocksim {
namespace signal_history_test {

// x1 = sin t from states (x1' = x2, x2' = -x1, x1(0) = 0, x2(0) = 1), so the solver
// steps on it and its error is the run's; d = x1 delayed by tau.
Diagram delayed_sine(double tau) {
  Diagram d("delayed_sine");
  d.add("Integrator", "x1", {{"x0", "0"}});
  d.add("Integrator", "x2", {{"x0", "1"}});
  d.add("Gain", "minus", {{"K", "-1"}});
  d.add("TransportDelay", "d", {{"delay", std::to_string(tau)}, {"y0", "0"}});
  d.connect("x2", "x1.u");
  d.connect("x1", "minus.u");
  d.connect("minus", "x2.u");
  d.connect("x1", "d.u");
  d.log("x1", "x1");
  d.log("d", "d");
  return d;
}

SimulationOptions options(double t_end, double rtol, double dt = 0.01) {
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = dt;
  o.solver.rtol = rtol;
  return o;
}

double max_delay_error(const SimulationResult& r, double tau) {
  const auto t = r.column("time"), y = r.column("d");
  double worst = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double want = t[k] < tau ? 0.0 : std::sin(t[k] - tau);
    worst = std::max(worst, std::abs(y[k] - want));
  }
  return worst;
}

TEST(SignalHistory, DelayedSineFollowsTheAnalyticAnswerToTheTolerance) {
  for (double rtol : {1e-6, 1e-9}) {
    auto model = compile(delayed_sine(0.3));
    const SimulationResult r = simulate(*model, options(10, rtol));
    ASSERT_FALSE(r.failure) << *r.failure;
    // The state's own error is about rtol; the history's cubic adds no more.
    EXPECT_LT(max_delay_error(r, 0.3), 200 * rtol) << "rtol " << rtol;
  }
}

TEST(SignalHistory, EveryBackEndThatReportsStepsServesIt) {
  for (SolverMethod m : {SolverMethod::CvodeBdf, SolverMethod::CvodeAdams, SolverMethod::Rk4}) {
    auto model = compile(delayed_sine(0.3));
    SimulationOptions o = options(5, 1e-8);
    o.solver.method = m;
    o.solver.fixed_step = 1e-3;
    const SimulationResult r = simulate(*model, o);
    ASSERT_FALSE(r.failure) << *r.failure;
    EXPECT_LT(max_delay_error(r, 0.3), 1e-6) << r.solver;
  }
}

// x' = -x(t - 1), x = 1 on [-1, 0]. The method of steps (Bellman and Cooke):
//   [0, 1]  x = 1 - t
//   [1, 2]  x = t^2/2 - 2t + 3/2
//   [2, 3]  x = -(t-1)^3/6 + (t-1)^2 - 3(t-1)/2 + 1/6
double method_of_steps(double t) {
  if (t <= 1) return 1 - t;
  if (t <= 2) return t * t / 2 - 2 * t + 1.5;
  const double s = t - 1;
  return -s * s * s / 6 + s * s - 1.5 * s + 1.0 / 6;
}

Diagram delay_differential_equation() {
  Diagram d("dde");
  d.add("Integrator", "x", {{"x0", "1"}});
  d.add("TransportDelay", "lag", {{"delay", "1"}, {"y0", "1"}});
  d.add("Gain", "minus", {{"K", "-1"}});
  d.connect("x", "lag.u");
  d.connect("lag", "minus.u");
  d.connect("minus", "x.u");
  d.log("x", "x");
  return d;
}

TEST(SignalHistory, DelayDifferentialEquationMatchesTheMethodOfSteps) {
  auto model = compile(delay_differential_equation());
  // The breaking points t0 + k tau are solver stops: the solution's derivatives jump there.
  EXPECT_EQ(model->discontinuities(0, 3.5), (std::vector<double>{1, 2, 3}));
  const SimulationResult r = simulate(*model, options(3, 1e-9));
  ASSERT_FALSE(r.failure) << *r.failure;
  const auto t = r.column("time"), x = r.column("x");
  double worst = 0;
  for (size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::abs(x[k] - method_of_steps(t[k])));
  EXPECT_LT(worst, 1e-7);
  EXPECT_NEAR(x.back(), -1.0 / 6, 1e-7);
}

size_t peak_samples(double t_end) {
  auto model = compile(delayed_sine(0.3));
  const SimulationOptions o = options(t_end, 1e-6, 0.1);
  Simulator sim(*model, o);
  const SimulationResult r = sim.run();
  EXPECT_FALSE(r.failure);
  EXPECT_LE(sim.history()->samples(), sim.history()->peak_samples());
  return sim.history()->peak_samples();
}

TEST(SignalHistory, MemoryIsBoundedByTheDelayNotTheRunLength) {
  const size_t short_run = peak_samples(20), long_run = peak_samples(400);
  // Three samples a step over 0.3 s of delay and two steps more: the same on both runs.
  EXPECT_LT(short_run, 300u);
  EXPECT_LE(long_run, short_run + 6);
}

TEST(SignalHistory, BufferLimitFailsTheRunNamingTheBlock) {
  Diagram limited("limited");
  limited.add("Integrator", "x1", {{"x0", "0"}});
  limited.add("Integrator", "x2", {{"x0", "1"}});
  limited.add("Gain", "minus", {{"K", "-1"}});
  limited.add("TransportDelay", "d", {{"delay", "0.3"}, {"buffer_limit", "5"}});
  limited.connect("x2", "x1.u");
  limited.connect("x1", "minus.u");
  limited.connect("minus", "x2.u");
  limited.connect("x1", "d.u");
  limited.log("d", "d");
  auto model = compile(std::move(limited));
  const SimulationResult r = simulate(*model, options(2, 1e-8));
  ASSERT_TRUE(r.failure);
  EXPECT_NE(r.failure->find("block 'd' (TransportDelay): the history needs more than buffer_limit = 5"),
            std::string::npos)
      << *r.failure;
}

// A delay far shorter than the steps the solver would take on this slow sine: the
// step is capped at it, so the delay is still exact to the tolerance.
TEST(SignalHistory, ADelayShorterThanTheNaturalStepCapsTheStep) {
  auto model = compile(delayed_sine(0.002));
  const SimulationResult r = simulate(*model, options(3, 1e-8));
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_LT(max_delay_error(r, 0.002), 1e-6);
  EXPECT_GE(r.stats.steps, 1500);  // 3 s / 0.002 s
}

TEST(SignalHistory, Rk4WithAFixedStepLongerThanTheDelayIsRefused) {
  auto model = compile(delayed_sine(0.002));
  SimulationOptions o = options(1, 1e-8);
  o.solver.method = SolverMethod::Rk4;
  o.solver.fixed_step = 0.01;
  try {
    simulate(*model, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block 'd' (TransportDelay): delay 0.002 s is shorter than rk4's fixed_step 0.01 s"),
              std::string::npos)
        << e.what();
  }
}

// A source's edge at 0.5 arrives through a delay of 0.3 at 0.8, which is a solver
// stop too: the integral of the delayed step is (t - 0.8) exactly, not a smeared corner.
TEST(SignalHistory, ADelayedEdgeIsASolverStop) {
  Diagram d("delayed_edge");
  d.add("Step", "edge", {{"time", "0.5"}});
  d.add("TransportDelay", "d", {{"delay", "0.3"}});
  d.add("Integrator", "x");
  d.connect("edge", "d.u");
  d.connect("d", "x.u");
  d.log("d", "d");
  d.log("x", "x");
  auto model = compile(std::move(d));
  const std::vector<double> stops = HistoryRecorder::stops(*model, 0, 2);
  EXPECT_NE(std::find_if(stops.begin(), stops.end(), [](double t) { return std::abs(t - 0.8) < 1e-12; }), stops.end());
  const SimulationResult r = simulate(*model, options(2, 1e-6, 0.05));
  ASSERT_FALSE(r.failure) << *r.failure;
  const auto t = r.column("time"), y = r.column("d"), x = r.column("x");
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(y[k], t[k] < 0.8 - 1e-9 ? 0.0 : 1.0, 1e-12) << "t = " << t[k];
    EXPECT_NEAR(x[k], std::max(0.0, t[k] - 0.8), 1e-10) << "t = " << t[k];
  }
}

// IDA (which a diagram with an algebraic loop needs) does not report its steps.
TEST(SignalHistory, AnAlgebraicLoopBesideAHistoryIsRefused) {
  Diagram d = delayed_sine(0.3);
  d.add("Constant", "one", {{"value", "1"}});
  d.add("Sum", "loop", {{"signs", "+-"}});
  d.add("Gain", "half", {{"K", "0.5"}});
  d.connect("one", "loop.in1");
  d.connect("half", "loop.in2");
  d.connect("loop", "half.u");
  d.log("loop", "loop");
  auto model = compile(std::move(d));
  ASSERT_GT(model->num_algebraic(), 0);
  try {
    simulate(*model, options(1, 1e-6));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block 'd' (TransportDelay) records a signal history, which needs a solver "
                                         "that reports its steps"),
              std::string::npos)
        << e.what();
  }
}

// A source's edge at 0.75 stops and restarts the solver; what was recorded before
// stays, so the delay reads across the restart unchanged.
TEST(SignalHistory, RestartsKeepTheHistory) {
  Diagram d = delayed_sine(0.3);
  d.add("Step", "edge", {{"time", "0.75"}});
  d.add("Integrator", "count");
  d.connect("edge", "count.u");
  auto model = compile(std::move(d));
  const SimulationResult r = simulate(*model, options(2, 1e-9));
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_GE(r.stats.restarts, 1);
  EXPECT_LT(max_delay_error(r, 0.3), 2e-7);
}

}  // namespace
}  // namespace blocksim
