// Solver accuracy against closed-form solutions, on every solver method: each
// diagram is built in C++, simulated, and every logged sample is compared with the
// analytic solution.
//
// The bounds:
// - CVODE keeps each step's estimated local error below rtol*|x| + atol (WRMS norm;
//   here atol = rtol * nominal, nominal 1): the tolerance bounds the error committed
//   per step, not the global error. How the local errors add up depends on the
//   problem:
//   * one that forgets its errors (the lag after its step, the damped spring)
//     damps each local error before the next ones pile up, so the global error
//     saturates at a few tol: we assert 20 * rtol * scale (scale: the largest
//     magnitude of the solution), with margin for the estimate being an estimate
//     and for the interpolation to the output times;
//   * one that does not (the undamped spring keeps every phase error; exponential
//     growth keeps every relative error) accumulates them over the run, in
//     proportion to how many of its own time units 1/|lambda| the run spans: we
//     assert 20 * rtol * scale * |lambda| T.
//   Both stay far below what a wrong equation, a smeared discontinuity (error ~ h *
//   jump) or a broken interpolation gives. rtol is the default, 1e-6.
// - RK4 applied to x' = lambda x multiplies the state by R(z) = 1 + z + z^2/2 + z^3/6
//   + z^4/24 (z = h lambda) per step, against e^z exactly: the local error is
//   |z|^5/120 times the deviation from equilibrium, and over T/h steps the global
//   error is at most T |lambda|^5 h^4 / 120 * scale (the O(h^4) bound with its
//   leading constant; for growth, relative to the end value). For the oscillators
//   |lambda| = omega; the damped one is not normal, but in the coordinates
//   (x, v/omega) its eigenvector matrix [1 1; l conj(l)], l = -zeta + i sqrt(1 -
//   zeta^2), has condition number sqrt((1 + zeta) / (1 - zeta)) = 1.22 for zeta = 0.2,
//   which the factor 2 we allow covers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace solver_accuracy_test {

constexpr double kRtol = 1e-6;
constexpr double kRk4Step = 5e-3;

struct Case {
  Diagram diagram;
  double t_end;
  std::function<double(double)> exact;  // closed form of the logged column "y"
  double scale;                         // largest |y| over the run
  double lambda;                        // largest eigenvalue magnitude
  bool forgets_errors;                  // contractive: local errors are damped
};

SimulationOptions options_for(const std::string& method, double t_end) {
  SimulationOptions o;
  o.t_end = t_end;
  o.output_interval = 0.01;
  o.solver.method = parse_choice<SolverMethod>(method);
  o.solver.rtol = kRtol;
  o.solver.fixed_step = kRk4Step;
  return o;
}

struct Errors {
  double max_abs = 0;
  size_t rows = 0;
};

// Simulates the case and returns the largest deviation of "y" from the closed form.
Errors run(Case c, const std::string& method) {
  auto model = compile(std::move(c.diagram));
  SimulationResult r = simulate(*model, options_for(method, c.t_end));
  EXPECT_FALSE(r.failure) << *r.failure;
  std::vector<double> t = r.column("time"), y = r.column("y");
  Errors e;
  e.rows = t.size();
  for (size_t i = 0; i < t.size(); ++i) e.max_abs = std::max(e.max_abs, std::abs(y[i] - c.exact(t[i])));
  return e;
}

double bound(const Case& c, const std::string& method) {
  if (method == "rk4")
    return 2 * c.t_end * std::pow(c.lambda, 5) * std::pow(kRk4Step, 4) / 120 * c.scale;
  return 20 * kRtol * c.scale * (c.forgets_errors ? 1.0 : c.lambda * c.t_end);
}

// y = K/(tau s + 1) applied to a unit step at t_s: 0 before, K (1 - e^-(t-t_s)/tau) after.
// The step lies inside the run, so this also checks the restart at the edge.
Case first_order_lag() {
  const double K = 2.0, tau = 0.5, ts = 0.2;
  Case c{Diagram("lag"), 3.0, nullptr, K, 1 / tau, true};
  c.diagram.add("Step", "u", {{"time", "0.2"}});
  c.diagram.add("TransferFunction", "lag", {{"num", "2"}, {"den", "0.5, 1"}});
  c.diagram.connect("u", "lag");
  c.diagram.log("lag", "y");
  c.exact = [=](double t) { return t < ts ? 0.0 : K * (1 - std::exp(-(t - ts) / tau)); };
  return c;
}

// x'' = -2 zeta w x' - w^2 x from x = 1, v = 0, as two Integrators and Gains.
Case mass_spring(double zeta) {
  const double w = 2 * std::numbers::pi;  // 1 Hz, three periods
  Case c{Diagram("mass_spring"), 3.0, nullptr, 1.0, w, zeta > 0};
  Diagram& d = c.diagram;
  d.add("Integrator", "v", {{"x0", "0"}});
  d.add("Integrator", "x", {{"x0", "1"}});
  // Gains as expressions over pi, so they are exactly the w of the closed form.
  d.add("Gain", "spring", {{"K", "-(2*pi)^2"}});
  d.connect("v", "x");
  d.connect("x", "spring");
  if (zeta == 0) {
    d.connect("spring", "v");
    c.exact = [=](double t) { return std::cos(w * t); };
  } else {
    d.add("Gain", "damper", {{"K", "-2*" + std::to_string(zeta) + "*2*pi"}});
    d.add("Sum", "force", {{"signs", "++"}});
    d.connect("v", "damper");
    d.connect("spring", "force.in1");
    d.connect("damper", "force.in2");
    d.connect("force", "v");
    const double wd = w * std::sqrt(1 - zeta * zeta);
    c.exact = [=](double t) {
      return std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
    };
  }
  d.log("x", "y");
  return c;
}

// x' = a x from 1: e^(a t). The error grows with the solution; scale is its end value.
Case exponential_growth() {
  const double a = 1.5, T = 2.0;
  Case c{Diagram("growth"), T, nullptr, std::exp(a * T), a, false};
  c.diagram.add("Integrator", "x", {{"x0", "1"}});
  c.diagram.add("Gain", "a", {{"K", "1.5"}});
  c.diagram.connect("x", "a");
  c.diagram.connect("a", "x");
  c.diagram.log("x", "y");
  c.exact = [=](double t) { return std::exp(a * t); };
  return c;
}

class SolverAccuracy : public ::testing::TestWithParam<std::string> {};

TEST_P(SolverAccuracy, FirstOrderLagStepResponse) {
  Case c = first_order_lag();
  double b = bound(c, GetParam());
  Errors e = run(std::move(c), GetParam());
  EXPECT_EQ(e.rows, 301u);
  EXPECT_LT(e.max_abs, b);
}

TEST_P(SolverAccuracy, UndampedMassSpring) {
  Case c = mass_spring(0.0);
  double b = bound(c, GetParam());
  Errors e = run(std::move(c), GetParam());
  EXPECT_LT(e.max_abs, b);
}

TEST_P(SolverAccuracy, DampedMassSpring) {
  Case c = mass_spring(0.2);
  double b = bound(c, GetParam());
  Errors e = run(std::move(c), GetParam());
  EXPECT_LT(e.max_abs, b);
}

TEST_P(SolverAccuracy, ExponentialGrowth) {
  Case c = exponential_growth();
  double b = bound(c, GetParam());
  Errors e = run(std::move(c), GetParam());
  EXPECT_LT(e.max_abs, b);
}

// The bound follows the tolerance asked, not a fixed number: looser and tighter
// tolerances on the undamped spring (which keeps its errors), on both CVODE methods.
TEST(SolverAccuracyTolerance, CvodeErrorFollowsRtol) {
  for (const char* method : {"cvode-bdf", "cvode-adams"})
    for (double rtol : {1e-4, 1e-8}) {
      Case c = mass_spring(0.0);
      const double b = 20 * rtol * c.scale * c.lambda * c.t_end;
      auto model = compile(std::move(c.diagram));
      SimulationOptions o = options_for(method, c.t_end);
      o.solver.rtol = rtol;
      SimulationResult r = simulate(*model, o);
      std::vector<double> t = r.column("time"), y = r.column("y");
      double err = 0;
      for (size_t i = 0; i < t.size(); ++i) err = std::max(err, std::abs(y[i] - c.exact(t[i])));
      EXPECT_LT(err, b) << method << " rtol " << rtol;
      if (rtol == 1e-4) {
        EXPECT_GT(err, 1e-7) << "a loose tolerance should show";  // not silently tight
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, SolverAccuracy,
                         ::testing::Values("cvode-bdf", "cvode-adams", "rk4"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace blocksim
