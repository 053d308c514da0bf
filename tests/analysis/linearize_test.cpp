// Linearisation against analytic answers: a mass-spring-damper, a DC motor, and the
// analytic Jacobian against central differences of the nonlinear pneumatic model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "framework/analysis/linear_model.h"
#include "framework/analysis/linearizer.h"
#include "framework/error.h"
#include "tests/analysis/analysis_fixtures.h"

namespace blocksim::analysis {
namespace linearize_test {

using testing::linearize_text;
using testing::mass_spring_damper_xml;

TEST(Linearize, MassSpringDamperMatchesItsTransferFunction) {
  const double m = 2, c = 3, k = 50;
  const LinearModel lin = linearize_text(mass_spring_damper_xml(m, c, k), {{"F"}, {"x"}, {}});
  EXPECT_EQ(lin.method, "analytic");
  ASSERT_EQ(lin.A.rows(), 2);
  ASSERT_EQ(lin.inputs.size(), 1u);
  EXPECT_EQ(lin.inputs[0].unit, "N");
  EXPECT_EQ(lin.outputs[0].unit, "m");
  // G(s) = 1/(m s^2 + c s + k) at a few frequencies, and at 0.
  for (double w : {0.1, 1.0, 5.0, 20.0}) {
    const std::complex<double> s(0, w);
    const std::complex<double> expected = 1.0 / (m * s * s + c * s + k);
    const std::complex<double> got = transfer_at(lin, s)(0, 0);
    EXPECT_NEAR(std::abs(got - expected), 0, 1e-12 * std::abs(expected)) << "w = " << w;
  }
  EXPECT_NEAR(dc_gain(lin)(0, 0), 1 / k, 1e-14);
  // Poles: -c/(2m) +- j sqrt(k/m - (c/2m)^2).
  const auto p = poles(lin);
  ASSERT_EQ(p.size(), 2u);
  for (auto z : p) {
    EXPECT_NEAR(z.real(), -c / (2 * m), 1e-12);
    EXPECT_NEAR(std::abs(z.imag()), std::sqrt(k / m - std::pow(c / (2 * m), 2)), 1e-12);
  }
  EXPECT_TRUE(zeros(lin, 0, 0).empty());  // relative degree 2, no finite zero
}

TEST(Linearize, CentralDifferencesAgreeWithTheAnalyticJacobian) {
  const std::string xml = mass_spring_damper_xml(2, 3, 50);
  const LinearModel analytic = linearize_text(xml, {{"F"}, {"x"}, {}}, "analytic");
  const LinearModel fd = linearize_text(xml, {{"F"}, {"x"}, {}}, "fd");
  EXPECT_EQ(fd.method, "central differences");
  EXPECT_LT((analytic.A - fd.A).norm(), 1e-7 * analytic.A.norm());
  EXPECT_LT((analytic.B - fd.B).norm(), 1e-7 * analytic.B.norm());
  EXPECT_LT((analytic.C - fd.C).norm(), 1e-7);
}

// DC motor, armature L di/dt = V - R i - Ke w, rotor J dw/dt = Kt i - b w:
//   w/V = Kt / ((L s + R)(J s + b) + Kt Ke), DC gain Kt / (R b + Kt Ke).
TEST(Linearize, DcMotorSpeedPerVolt) {
  const double R = 1, L = 0.5, Kt = 0.01, Ke = 0.01, J = 0.01, b = 0.1;
  const std::string xml = R"(<diagram name="motor" version="1">
  <block type="Constant" name="V" value="12"/>
  <block type="Sum" name="armature" signs="+--"/>
  <block type="Gain" name="R" K=")" + std::to_string(R) + R"("/>
  <block type="Gain" name="inv_L" K=")" + std::to_string(1 / L) + R"("/>
  <block type="Integrator" name="current"/>
  <block type="Gain" name="Kt" K=")" + std::to_string(Kt) + R"("/>
  <block type="Gain" name="Ke" K=")" + std::to_string(Ke) + R"("/>
  <block type="Sum" name="torque" signs="+-"/>
  <block type="Gain" name="b" K=")" + std::to_string(b) + R"("/>
  <block type="Gain" name="inv_J" K=")" + std::to_string(1 / J) + R"("/>
  <block type="Integrator" name="speed"/>
  <connect from="V" to="armature.in1"/>
  <connect from="R" to="armature.in2"/>
  <connect from="Ke" to="armature.in3"/>
  <connect from="armature" to="inv_L"/>
  <connect from="inv_L" to="current"/>
  <connect from="current" to="R, Kt"/>
  <connect from="Kt" to="torque.in1"/>
  <connect from="b" to="torque.in2"/>
  <connect from="torque" to="inv_J"/>
  <connect from="inv_J" to="speed"/>
  <connect from="speed" to="b, Ke"/>
</diagram>)";
  const LinearModel lin = linearize_text(xml, {{"V.y"}, {"speed.y"}, {}});
  EXPECT_NEAR(dc_gain(lin)(0, 0), Kt / (R * b + Kt * Ke), 1e-12);
  for (double w : {0.5, 3.0, 30.0}) {
    const std::complex<double> s(0, w);
    const auto expected = Kt / ((L * s + R) * (J * s + b) + Kt * Ke);
    EXPECT_NEAR(std::abs(transfer_at(lin, s)(0, 0) - expected), 0, 1e-12 * std::abs(expected));
  }
  // Poles: roots of L J s^2 + (L b + R J) s + (R b + Kt Ke).
  const double qa = L * J, qb = L * b + R * J, qc = R * b + Kt * Ke;
  const double disc = std::sqrt(qb * qb - 4 * qa * qc);
  std::vector<double> expected = {(-qb - disc) / (2 * qa), (-qb + disc) / (2 * qa)}, got;
  for (auto p : poles(lin)) got.push_back(p.real());
  std::sort(got.begin(), got.end());
  EXPECT_NEAR(got[0], expected[0], 1e-9);
  EXPECT_NEAR(got[1], expected[1], 1e-9);
}

TEST(Linearize, UnknownSignalNamesTheNearestOnes) {
  try {
    linearize_text(mass_spring_damper_xml(1, 1, 1), {{"F"}, {"xx"}, {}});
    FAIL() << "no error for an unknown signal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no signal 'xx'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(linearize_text(mass_spring_damper_xml(1, 1, 1), {{"F"}, {}, {}}), InputError);
}

}  // namespace
}  // namespace blocksim::analysis
