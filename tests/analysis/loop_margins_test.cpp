// Frequency response and margins of a PI loop around a first-order lag, against the
// margins worked out by hand, and the loop opened at the controller output.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/analysis/frequency_response.h"
#include "tests/analysis/analysis_fixtures.h"

namespace blocksim::analysis {
namespace loop_margins_test {

// Plant P(s) = K/(tau s + 1) with K = 1, tau = 1 s; PI C(s) = Kp + Ki/s, Kp = 1,
// Ki = 0.5 1/s (the PID block with Kd = 0). Loop transfer
//   L(s) = (s + 0.5) / (s (s + 1)).
// Gain crossover |L(jw)| = 1: w^2 + 0.25 = w^2 (w^2 + 1)  =>  w^4 = 0.25,
//   w_c = 1/sqrt(2) = 0.70711 rad/s = 0.112540 Hz.
// Phase there: atan(w_c/0.5) - 90 - atan(w_c) = 54.7356 - 90 - 35.2644 = -70.5288 deg,
//   so PM = 180 - 70.5288 = 109.4712 deg (= 90 + 2 atan(1/sqrt(2)) - ... exactly
//   180 - 90 + atan(sqrt 2) - atan(1/sqrt 2)).
// The phase stays above -180 (it tends to -90 at both ends): no phase crossover,
// an infinite gain margin. Closed loop s^2 + 2 s + 0.5: stable.
TEST(LoopMargins, PiAroundFirstOrderLagHasTheHandComputedPhaseMargin) {
  const LinearModel loop = testing::linearize_text(testing::pi_loop_xml(), {{}, {}, {"u"}});
  ASSERT_TRUE(loop.loop_transfer);
  EXPECT_EQ(loop.method, "analytic");
  // L(s) itself at a few points.
  for (double w : {0.1, 0.7, 4.0}) {
    const std::complex<double> s(0, w);
    const auto expected = (s + 0.5) / (s * (s + 1.0));
    EXPECT_NEAR(std::abs(transfer_at(loop, s)(0, 0) - expected), 0, 1e-9 * std::abs(expected));
  }
  const auto f = log_frequencies(1e-3, 1e2, 300);
  const LoopMargins margins = loop_margins(loop, 0, 0, f);
  ASSERT_TRUE(margins.phase_margin);
  const double pm = 90 + (std::atan(std::sqrt(2.0)) - std::atan(1 / std::sqrt(2.0))) * 180 / std::numbers::pi;
  EXPECT_NEAR(pm, 109.4712, 1e-4);  // the hand value above
  EXPECT_NEAR(margins.phase_margin->margin, pm, 1e-6);
  EXPECT_NEAR(margins.phase_margin->frequency, 1 / std::sqrt(2.0) / (2 * std::numbers::pi), 1e-9);
  EXPECT_FALSE(margins.gain_margin);
  EXPECT_TRUE(margins.closed_loop_stable);
  // |S(jw)|^2 = w^2 (w^2 + 1) / ((0.5 - w^2)^2 + 4 w^2) < 1 at every w, tending to 1
  // as w grows (L has relative degree 1): the peak is at the grid's top, just below 1.
  EXPECT_LT(margins.sensitivity_peak, 1.0);
  const double w = 2 * std::numbers::pi * 100;
  EXPECT_NEAR(margins.sensitivity_peak, std::sqrt(w * w * (w * w + 1) / (std::pow(0.5 - w * w, 2) + 4 * w * w)), 1e-9);
}

// Unit negative feedback around K/(s+1)^3, opened at the gain's output.
std::string lag3_loop_xml(double K) {
  return R"(<diagram name="lag3" version="1">
  <block type="Constant" name="ref" value="0"/>
  <block type="Sum" name="error" signs="+-"/>
  <block type="Gain" name="k" K=")" + std::to_string(K) + R"("/>
  <block type="TransferFunction" name="plant" num="1" den="1, 3, 3, 1"/>
  <connect from="ref" to="error.in1"/>
  <connect from="plant" to="error.in2"/>
  <connect from="error" to="k"/>
  <connect from="k" to="plant"/>
</diagram>)";
}

// A third-order loop with a finite gain margin: L(s) = K/(s+1)^3. Phase -180 deg
// where 3 atan(w) = 180 deg, w = sqrt(3); |L| there = K/8, so GM = 20 log10(8/K).
TEST(LoopMargins, ThirdOrderLagGainMargin) {
  const double K = 2;
  const LinearModel loop = testing::linearize_text(lag3_loop_xml(K), {{}, {}, {"k.y"}});
  const LoopMargins margins = loop_margins(loop, 0, 0, log_frequencies(1e-3, 1e2, 200));
  ASSERT_TRUE(margins.gain_margin);
  EXPECT_NEAR(margins.gain_margin->margin, 20 * std::log10(8 / K), 1e-8);
  EXPECT_NEAR(margins.gain_margin->frequency, std::sqrt(3.0) / (2 * std::numbers::pi), 1e-9);
  EXPECT_TRUE(margins.closed_loop_stable);
  // Closed-loop bandwidth of T = L/(1+L) and DC gain of T = K/(1+K).
  ASSERT_TRUE(margins.bandwidth);
  const double bw = *margins.bandwidth * 2 * std::numbers::pi;
  const std::complex<double> s(0, bw), l = K / std::pow(s + 1.0, 3);
  EXPECT_NEAR(std::abs(l / (1.0 + l)), K / (1 + K) / std::sqrt(2.0), 1e-8);
}

TEST(LoopMargins, UnstableClosedLoopIsReported) {
  // K = 10 > 8: the closed loop of K/(s+1)^3 is unstable, GM negative.
  const LinearModel loop = testing::linearize_text(lag3_loop_xml(10), {{}, {}, {"k.y"}});
  const LoopMargins margins = loop_margins(loop, 0, 0, log_frequencies(1e-3, 1e2, 200));
  EXPECT_FALSE(margins.closed_loop_stable);
  EXPECT_FALSE(margins.closed_loop_marginal);
  ASSERT_TRUE(margins.gain_margin);
  EXPECT_NEAR(margins.gain_margin->margin, 20 * std::log10(8.0 / 10.0), 1e-8);
}

TEST(LoopMargins, APoleAtZeroThatNoInputMovesIsMarginal) {
  // The K = 2 loop plus an integrator of a constant 0 beside it: its pole s = 0
  // stays in the closed loop, every other pole is stable.
  std::string xml = lag3_loop_xml(2);
  xml.insert(xml.rfind("</diagram>"), R"(  <block type="Constant" name="zero" value="0"/>
  <block type="Integrator" name="drift"/>
  <connect from="zero" to="drift"/>
)");
  const LinearModel loop = testing::linearize_text(xml, {{}, {}, {"k.y"}});
  const LoopMargins margins = loop_margins(loop, 0, 0, log_frequencies(1e-3, 1e2, 200));
  EXPECT_FALSE(margins.closed_loop_stable);
  EXPECT_TRUE(margins.closed_loop_marginal);
  EXPECT_NEAR(margins.gain_margin->margin, 20 * std::log10(8.0 / 2.0), 1e-8);  // unchanged
}

}  // namespace
}  // namespace blocksim::analysis
