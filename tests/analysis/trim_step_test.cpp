// Trim on a nonlinear spring (x'' = u - x^3 - c x'), and the linearised step
// response against the nonlinear simulation for a small step.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/analysis/linearizer.h"
#include "framework/analysis/trim.h"
#include "framework/error.h"
#include "framework/simulation/simulation.h"
#include "tests/analysis/analysis_fixtures.h"

namespace blocksim::analysis {
namespace trim_step_test {

// x'' = u - x^3 - c x', u a Constant u0; the cube is Product(x, x, x).
// Equilibrium: x = cbrt(u0), v = 0. Linearised: A = [0 1; -3 x0^2 -c], B = [0; 1].
std::string cubic_spring_xml(double u0, double x0) {
  return R"(<diagram name="cubic" version="1">
  <parameters><param name="u0" value=")" + std::to_string(u0) + R"("/></parameters>
  <block type="Constant" name="u" value="u0"/>
  <block type="Sum" name="net" signs="+--"/>
  <block type="Integrator" name="vel" x0="0"/>
  <block type="Integrator" name="pos" x0=")" + std::to_string(x0) + R"("/>
  <block type="Product" name="cube" ops="***"/>
  <block type="Gain" name="damping" K="1"/>
  <connect from="u" to="net.in1"/>
  <connect from="cube" to="net.in2"/>
  <connect from="damping" to="net.in3"/>
  <connect from="net" to="vel"/>
  <connect from="vel" to="pos, damping"/>
  <connect from="pos" to="cube.in1, cube.in2, cube.in3"/>
  <log signal="pos" as="x"/>
  <log signal="u" as="u"/>
  <simulation t_end="12" rtol="1e-10" output_interval="0.01"/>
</diagram>)";
}

TEST(Trim, FindsTheEquilibriumOfANonlinearSpring) {
  TrimSpec spec;
  const TrimResult r = trim(testing::load_text(cubic_spring_xml(8, 0.5)), spec);
  ASSERT_TRUE(r.converged) << r.residual;
  EXPECT_EQ(r.method, "analytic");
  ASSERT_EQ(r.point.states.size(), 2u);
  EXPECT_EQ(r.point.states[0].name, "vel.x");
  EXPECT_NEAR(r.point.states[0].value, 0, 1e-9);
  EXPECT_NEAR(r.point.states[1].value, 2, 1e-9);  // cbrt(8)
  EXPECT_LT(r.residual, 1e-10);
}

TEST(Trim, FixedStateAndFreeInput) {
  // Hold x = 3: the input must supply x^3 = 27, so d = 27 - u0 = 26.
  TrimSpec spec;
  spec.fixed = {{"pos.x", 3, {}}};
  spec.free_inputs = {"u"};
  const TrimResult r = trim(testing::load_text(cubic_spring_xml(1, 0.5)), spec);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_NEAR(r.inputs[0].second, 26, 1e-8);
  EXPECT_EQ(r.point.states[1].value, 3);  // held exactly
}

TEST(Trim, UnknownFixedStateIsBadInput) {
  TrimSpec spec;
  spec.fixed = {{"pos.xx", 3, {}}};
  try {
    trim(testing::load_text(cubic_spring_xml(1, 0.5)), spec);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'pos.x'"), std::string::npos) << e.what();
  }
}

// The step response of (A, B, C, D) integrated by RK4 here, independently of the
// engine's solvers.
std::vector<double> linear_step(const LinearModel& m, double du, double dt, int steps, int every) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.A.rows());
  const Eigen::VectorXd b = m.B.col(0) * du;
  auto f = [&](const Eigen::VectorXd& s) { Eigen::VectorXd r = m.A * s + b; return r; };
  std::vector<double> y;
  for (int k = 0; k <= steps; ++k) {
    if (k % every == 0) y.push_back((m.C * x)(0) + m.D(0, 0) * du);
    const Eigen::VectorXd k1 = f(x), k2 = f(x + dt / 2 * k1), k3 = f(x + dt / 2 * k2), k4 = f(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return y;
}

TEST(LinearStep, SmallStepFollowsTheLinearisation) {
  // Operating point x = 1 at u0 = 1; the step takes u to 1 + du.
  const LinearModel lin = testing::linearize_text(cubic_spring_xml(1, 1), {{"u"}, {"x"}, {}});
  // States vel.x, pos.x: d(v')/dv = -c = -1, d(v')/dx = -3 x0^2 = -3, d(x')/dv = 1.
  EXPECT_NEAR(lin.A(0, 0), -1, 1e-12);
  EXPECT_NEAR(lin.A(0, 1), -3, 1e-12);
  EXPECT_NEAR(lin.A(1, 0), 1, 1e-12);
  auto deviation = [&](double du) {
    LoadOptions load;
    load.overrides = {{"u0", std::to_string(1 + du)}};
    LoadedDiagram loaded = load_diagram_text(cubic_spring_xml(1, 1), "cubic.xml", load);
    auto model = compile(std::move(loaded.diagram));
    const SimulationResult r = simulate(*model, loaded.simulation);
    const std::vector<double> x = r.column("x");
    const std::vector<double> y = linear_step(lin, du, 1e-4, 120000, 100);
    EXPECT_EQ(x.size(), y.size());
    double worst = 0, peak = 0;
    for (size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
      worst = std::max(worst, std::abs((x[k] - 1) - y[k]));
      peak = std::max(peak, std::abs(y[k]));
    }
    return worst / peak;
  };
  // The nonlinear error is second order in the step: 1 % at du = 0.01, ten times
  // that at du = 0.1.
  const double small = deviation(0.01), large = deviation(0.1);
  EXPECT_LT(small, 0.015);
  EXPECT_GT(large, 5 * small);
}

}  // namespace
}  // namespace blocksim::analysis
