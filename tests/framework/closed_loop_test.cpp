// Closed loops of the PID block around a first-order plant G = K/(tau s + 1), a
// TransferFunction, whose step responses are known in closed form:
//
//   ref (unit step at 0) -> err = ref - y -> pid -> plant -> y
//
// 1. PI with the zero on the plant pole, Kp/Ki = tau: C = Ki (tau s + 1)/s cancels it,
//    the loop is L = K Ki / s and the closed loop T = 1/(s/(K Ki) + 1): first order,
//    y = 1 - exp(-K Ki t), no overshoot, 2 % settling at ln(50)/(K Ki).
// 2. Pure integral action (Kp = Kd = 0): C = Ki/s, T = K Ki / (tau s^2 + s + K Ki),
//    the standard second order with wn^2 = K Ki / tau and 2 zeta wn = 1 / tau:
//    overshoot exp(-zeta pi / sqrt(1 - zeta^2)), peak at pi / wd, wd = wn sqrt(1 - zeta^2).
// The anti-windup paths are inert: no output limits (umin = -inf, umax = inf).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/studies/metrics.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace closed_loop_test {

constexpr double kK = 2.0, kTau = 0.5;

// Full precision: std::to_string keeps 6 decimals.
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

SimulationResult run_loop(double kp, double ki, double t_end) {
  Diagram d("pid_loop");
  d.add("Step", "ref", {{"time", "0"}, {"final", "1"}});
  d.add("Sum", "err", {{"signs", "+-"}});
  d.add("PID", "pid", {{"Kp", num(kp)}, {"Ki", num(ki)}, {"Kd", "0"}});
  d.add("TransferFunction", "plant", {{"num", num(kK)}, {"den", num(kTau) + ", 1"}});
  d.connect("ref", "err.in1");
  d.connect("plant", "err.in2");
  d.connect("err", "pid.e");
  d.connect("pid.u", "plant");
  d.log("plant", "y");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = 1e-3;
  o.solver.rtol = 1e-8;
  SimulationResult r = simulate(*model, o);
  EXPECT_FALSE(r.failure) << *r.failure;
  return r;
}

TEST(ClosedLoop, PiCancellingThePlantPoleGivesAFirstOrderLoop) {
  const double ki = 2.0, kp = kTau * ki;  // closed-loop time constant 1/(K Ki) = 0.25 s
  SimulationResult r = run_loop(kp, ki, 3.0);
  std::vector<double> t = r.column("time"), y = r.column("y");
  for (size_t i = 0; i < t.size(); ++i)
    ASSERT_NEAR(y[i], 1 - std::exp(-kK * ki * t[i]), 2e-6) << "t = " << t[i];
  metrics::StepMetrics m = metrics::step_metrics(t, y, 1.0, y.front());
  EXPECT_NEAR(m.overshoot_percent, 0.0, 1e-4);
  ASSERT_TRUE(m.settling_time);
  EXPECT_NEAR(*m.settling_time, std::log(50.0) / (kK * ki), 1e-3);  // 0.978 s, on a 1 ms grid
  // Over the last second, [2, 3] s, the error is still e^(-4 t) on average:
  // (e^-8 - e^-12) / 4 = 8.4e-5.
  EXPECT_NEAR(m.steady_state_error, (std::exp(-8.0) - std::exp(-12.0)) / 4, 1e-6);
}

TEST(ClosedLoop, IntegralControlOvershootMatchesTheSecondOrderFormula) {
  const double zeta = 0.3;
  const double wn = 1 / (2 * kTau * zeta);  // from 2 zeta wn = 1/tau: 3.33 rad/s
  const double ki = wn * wn * kTau / kK;    // from wn^2 = K Ki / tau: 2.78 1/s
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double overshoot = 100 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));  // 37.2 %
  SimulationResult r = run_loop(0.0, ki, 8.0);
  std::vector<double> t = r.column("time"), y = r.column("y");
  for (size_t i = 0; i < t.size(); ++i) {
    double exact = 1 - std::exp(-zeta * wn * t[i]) * (std::cos(wd * t[i]) + zeta / std::sqrt(1 - zeta * zeta) *
                                                                             std::sin(wd * t[i]));
    ASSERT_NEAR(y[i], exact, 1e-5) << "t = " << t[i];
  }
  metrics::StepMetrics m = metrics::step_metrics(t, y, 1.0, y.front());
  // The 1 ms grid misses the true peak by at most y''/2 * (0.5 ms)^2 ~ 1e-6: no
  // visible difference in percent.
  EXPECT_NEAR(m.overshoot_percent, overshoot, 1e-3);
  EXPECT_NEAR(m.peak_time, std::numbers::pi / wd, 1e-3);
  // Settled after 8 s (envelope e^-8 = 3e-4): no steady-state error with an integrator.
  EXPECT_NEAR(y.back(), 1.0, 1e-3);
  ASSERT_TRUE(m.settling_time);
  // 2 % settling of the envelope: e^(-zeta wn ts)/sqrt(1 - zeta^2) = 0.02 gives an
  // upper bound on the last exit from the band.
  EXPECT_LT(*m.settling_time, -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * wn));
}

}  // namespace
}  // namespace blocksim
