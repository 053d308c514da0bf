#include "framework/studies/metrics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace blocksim::metrics {
namespace metrics_test {

using ::testing::HasSubstr;

struct Signal {
  std::vector<double> t, y;
};

// Samples f on [t0, t1] with step dt; times as t0 + k*dt so the grid does not drift.
Signal sample(double t0, double t1, double dt, const std::function<double(double)>& f) {
  Signal s;
  const auto n = static_cast<long>(std::llround((t1 - t0) / dt));
  for (long k = 0; k <= n; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;
    s.t.push_back(t);
    s.y.push_back(f(t));
  }
  return s;
}

// Unit-step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), 0 < zeta < 1.
double second_order(double t, double zeta, double wn) {
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return 1.0 - std::exp(-zeta * wn * t) / std::sqrt(1.0 - zeta * zeta) *
                   std::sin(wd * t + std::acos(zeta));
}

double expected_overshoot(double zeta) {
  return 100.0 * std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
}

TEST(StepMetrics, FirstOrderResponseHasAnalyticRiseAndSettlingTimes) {
  const double tau = 0.5;
  const double h = 0.1;
  const auto s = sample(0.0, 5.0, 1e-5, [&](double t) { return h * (1.0 - std::exp(-t / tau)); });
  const StepMetrics m = step_metrics(s.t, s.y, h, 0.0);
  ASSERT_TRUE(m.rise_time);
  EXPECT_NEAR(*m.rise_time, tau * std::log(9.0), 1e-4);
  EXPECT_NEAR(*m.t10, tau * std::log(10.0 / 9.0), 1e-4);
  ASSERT_TRUE(m.settling_time);
  EXPECT_NEAR(*m.settling_time, tau * std::log(50.0), 1e-4);
  EXPECT_EQ(m.overshoot_percent, 0.0);
  EXPECT_DOUBLE_EQ(m.step_height, h);
  // Mean of h*exp(-t/tau) over the last second [4, 5].
  const double sse = h * tau * (std::exp(-4.0 / tau) - std::exp(-5.0 / tau));
  EXPECT_NEAR(m.steady_state_error, sse, 1e-9);
}

TEST(StepMetrics, RiseTimeInterpolatesBetweenCoarseSamples) {
  // A ramp sampled every 0.25 s: 10 % at 0.1 s and 90 % at 0.9 s fall between samples.
  const auto s = sample(0.0, 2.0, 0.25, [](double t) { return std::min(t, 1.0); });
  const StepMetrics m = step_metrics(s.t, s.y, 1.0, 0.0);
  EXPECT_NEAR(*m.t10, 0.1, 1e-12);
  EXPECT_NEAR(*m.t90, 0.9, 1e-12);
  EXPECT_NEAR(*m.rise_time, 0.8, 1e-12);
  EXPECT_NEAR(*m.settling_time, 0.98, 1e-12);
}

TEST(StepMetrics, UnderdampedSecondOrderOvershootMatchesZeta) {
  for (const double zeta : {0.2, 0.5, 0.7}) {
    const double wn = 10.0;
    const auto s = sample(0.0, 6.0, 1e-4, [&](double t) { return second_order(t, zeta, wn); });
    const StepMetrics m = step_metrics(s.t, s.y, 1.0, 0.0);
    EXPECT_NEAR(m.overshoot_percent, expected_overshoot(zeta), 1e-3) << "zeta " << zeta;
    EXPECT_NEAR(m.peak_time, std::numbers::pi / (wn * std::sqrt(1.0 - zeta * zeta)), 1e-4);
    // Settling: on the band edge at the settling time and inside it for good after.
    ASSERT_TRUE(m.settling_time);
    EXPECT_NEAR(std::abs(second_order(*m.settling_time, zeta, wn) - 1.0), 0.02, 1e-6);
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      if (s.t[i] > *m.settling_time) {
        ASSERT_LE(std::abs(s.y[i] - 1.0), 0.02) << s.t[i];
      }
    }
  }
}

TEST(StepMetrics, NegativeStepMirrorsPositiveOne) {
  const double tau = 0.2;
  const double x0 = 0.35;
  const double h = -0.2;
  const auto s =
      sample(0.0, 3.0, 1e-5, [&](double t) { return x0 + h * (1.0 - std::exp(-t / tau)); });
  const StepMetrics m = step_metrics(s.t, s.y, x0 + h, x0);
  EXPECT_DOUBLE_EQ(m.step_height, h);
  EXPECT_NEAR(*m.rise_time, tau * std::log(9.0), 1e-4);
  EXPECT_NEAR(*m.settling_time, tau * std::log(50.0), 1e-4);
  EXPECT_EQ(m.overshoot_percent, 0.0);

  // Undershooting below a lower reference is overshoot of a negative step.
  const double zeta = 0.4;
  const auto u = sample(0.0, 5.0, 1e-4, [&](double t) { return 2.0 - 3.0 * second_order(t, zeta, 8.0); });
  const StepMetrics mu = step_metrics(u.t, u.y, -1.0, 2.0);
  EXPECT_NEAR(mu.overshoot_percent, expected_overshoot(zeta), 1e-3);
  EXPECT_LT(mu.peak_value, -1.0);
}

TEST(StepMetrics, SignalOutsideTheBandAtTheEndIsNotSettled) {
  // Reaches the reference but keeps oscillating with 10 % amplitude (band is 2 %).
  const auto s = sample(0.0, 10.25, 1e-3, [](double t) {
    return t < 1.0 ? t : 1.0 + 0.1 * std::sin(2.0 * std::numbers::pi * (t - 1.0));
  });
  const StepMetrics m = step_metrics(s.t, s.y, 1.0, 0.0);
  EXPECT_FALSE(m.settling_time);
  ASSERT_TRUE(m.rise_time);
  EXPECT_NEAR(m.overshoot_percent, 10.0, 1e-4);
}

TEST(StepMetrics, SignalThatStallsHalfWayHasNoRiseOrSettlingTime) {
  const auto s = sample(0.0, 10.0, 1e-3, [](double t) { return 0.5 * (1.0 - std::exp(-t)); });
  const StepMetrics m = step_metrics(s.t, s.y, 1.0, 0.0);
  EXPECT_TRUE(m.t10);
  EXPECT_FALSE(m.t90);
  EXPECT_FALSE(m.rise_time);
  EXPECT_FALSE(m.settling_time);
  EXPECT_NEAR(m.steady_state_error, 0.5, 1e-4);
}

TEST(StepMetrics, TimesAreMeasuredFromTheFirstSample) {
  const double tau = 0.5;
  const auto s = sample(3.0, 8.0, 1e-5, [&](double t) { return 1.0 - std::exp(-(t - 3.0) / tau); });
  const StepMetrics m = step_metrics(s.t, s.y, 1.0, 0.0);
  EXPECT_NEAR(*m.settling_time, tau * std::log(50.0), 1e-4);
  EXPECT_NEAR(*m.t90, tau * std::log(10.0), 1e-4);
}

TEST(StepMetrics, SteadyStateErrorIsTimeWeightedOverTheTail) {
  // Tail window [9, 10]: e = x_ref - x = 0.02 on [9, 9.1], then 0 on [9.1, 10], so the
  // time-weighted mean is 0.002. The 101 dense samples at the start of the window
  // would pull a plain sample mean up to about 0.0196.
  std::vector<double> t{0.0, 8.0};
  std::vector<double> x{0.0, 1.0};
  for (int k = 0; k <= 100; ++k) {
    t.push_back(9.0 + 0.001 * k);
    x.push_back(0.98);
  }
  t.push_back(9.1 + 1e-9);
  x.push_back(1.0);
  t.push_back(10.0);
  x.push_back(1.0);
  const StepMetrics m = step_metrics(t, x, 1.0, 0.0, 1.0);
  EXPECT_NEAR(m.steady_state_error, 0.002, 1e-8);
}

TEST(IntegralErrors, RmseOfSineOverWholePeriodsIsAmplitudeOverSqrt2) {
  const double a = 3e-3;
  const auto s = sample(0.0, 4.0, 1e-3, [&](double t) { return a * std::sin(2.0 * std::numbers::pi * 0.5 * t); });
  EXPECT_NEAR(rmse(s.t, s.y), a / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(ise(s.t, s.y), a * a / 2.0 * 4.0, 1e-15);
}

TEST(IntegralErrors, ItaeOfConstantIsHalfCTSquaredFromTheFirstSample) {
  const auto s = sample(2.0, 5.0, 0.01, [](double) { return -0.4; });
  EXPECT_NEAR(itae(s.t, s.y), 0.4 * 3.0 * 3.0 / 2.0, 1e-12);
  EXPECT_NEAR(iae(s.t, s.y), 0.4 * 3.0, 1e-12);
  EXPECT_NEAR(ise(s.t, s.y), 0.16 * 3.0, 1e-12);
  EXPECT_NEAR(rmse(s.t, s.y), 0.4, 1e-12);
}

TEST(IntegralErrors, IaeSplitsIntervalsAtSignChanges) {
  // e goes linearly from -1 to +1: |e| integrates to 1, not the trapezoid's 2.
  const std::vector<double> t{0.0, 2.0};
  const std::vector<double> e{-1.0, 1.0};
  EXPECT_NEAR(iae(t, e), 1.0, 1e-15);
  // ITAE: the negative half [0, 1] gets weight 0 at t = 0 and |e| = 0 at t = 1; the
  // positive half [1, 2] is the trapezoid 0.5 * (1 * 0 + 2 * 1) * 1.
  EXPECT_NEAR(itae(t, e), 0.5 * (0.0 + 2.0 * 1.0) * 1.0, 1e-15);
}

void expect_invalid(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    FAIL() << "expected std::invalid_argument containing '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(fragment));
  }
}

TEST(MetricsErrors, BadSamplesAreRejectedWithAClearMessage) {
  const std::vector<double> t{0.0, 1.0, 2.0};
  const std::vector<double> y{0.0, 1.0, 1.0};
  const std::vector<double> short_y{0.0, 1.0};
  expect_invalid([&] { (void)rmse(t, short_y); }, "differ in length (3 vs 2 samples)");
  expect_invalid([&] { (void)step_metrics(t, short_y, 1.0, 0.0); }, "metrics::step_metrics");
  const std::vector<double> one{0.0};
  expect_invalid([&] { (void)ise(one, one); }, "at least 2 samples");
  const std::vector<double> flat{0.0, 1.0, 1.0};
  expect_invalid([&] { (void)iae(flat, y); }, "strictly increasing");
  const std::vector<double> back{0.0, 2.0, 1.0};
  expect_invalid([&] { (void)itae(back, y); }, "t[2] = 1.000000 <= t[1] = 2.000000");
  const std::vector<double> nan_y{0.0, std::numeric_limits<double>::quiet_NaN(), 1.0};
  expect_invalid([&] { (void)rmse(t, nan_y); }, "non-finite value at sample 1");
}

TEST(MetricsErrors, StepMetricsRejectsZeroStepAndEmptyWindow) {
  const std::vector<double> t{0.0, 1.0, 2.0};
  const std::vector<double> y{0.0, 1.0, 1.0};
  expect_invalid([&] { (void)step_metrics(t, y, 0.5, 0.5); }, "step height");
  expect_invalid([&] { (void)step_metrics(t, y, 1.0, 0.0, 0.0); }, "tail_window must be > 0");
}

// A first-order lag h / (tau s + 1) stepped at t_step: x = 0 before, h (1 - exp(-(t -
// t_step) / tau)) after. Rise ln(9) tau, t10 ln(10/9) tau, t90 ln(10) tau, 2 %
// settling ln(50) tau, all from the step (MODEL.md section 3).
double delayed_lag(double t, double t_step, double tau, double h) {
  return t < t_step ? 0.0 : h * (1.0 - std::exp(-(t - t_step) / tau));
}

TEST(DelayedStep, FindStepTakesTheFirstSampleOffTheInitialValue) {
  const auto r = sample(0.0, 2.0, 0.01, [](double t) { return t >= 0.5 ? 3.0 : 1.0; });
  const Step step = find_step(r.t, r.y);
  EXPECT_DOUBLE_EQ(step.time, 0.5);
  EXPECT_EQ(step.final_value, 3.0);
  // A constant reference (or one stepped before the first sample): the first sample.
  const auto flat = sample(1.0, 2.0, 0.1, [](double) { return 0.25; });
  EXPECT_EQ(find_step(flat.t, flat.y).time, 1.0);
  EXPECT_EQ(find_step(flat.t, flat.y).final_value, 0.25);
  // Rounding in a computed reference is not a step.
  auto noisy = flat;
  noisy.y[3] += 1e-14;
  EXPECT_EQ(find_step(noisy.t, noisy.y).time, 1.0);
}

TEST(DelayedStep, FirstOrderLagSteppedAtHalfASecondHasTheAnalyticTimesFromTheStep) {
  const double tau = 0.2, h = 2.0, t_step = 0.5;
  const auto s = sample(0.0, 3.0, 1e-5, [&](double t) { return delayed_lag(t, t_step, tau, h); });
  const StepMetrics m = step_metrics(s.t, s.y, Step{t_step, h});
  EXPECT_EQ(m.step_time, t_step);
  EXPECT_DOUBLE_EQ(m.step_height, h);
  EXPECT_NEAR(*m.t10, tau * std::log(10.0 / 9.0), 1e-4);
  EXPECT_NEAR(*m.t90, tau * std::log(10.0), 1e-4);
  EXPECT_NEAR(*m.rise_time, tau * std::log(9.0), 1e-4);
  EXPECT_NEAR(*m.settling_time, -std::log(0.02) * tau, 1e-4);
  EXPECT_EQ(m.overshoot_percent, 0.0);
  // Monotone: its extreme is the last sample, 2.5 s after the step.
  EXPECT_NEAR(m.peak_time, 3.0 - t_step, 1e-9);
  // The same samples judged as if stepped at t = 0 put the 0.5 s delay into every time.
  const StepMetrics from_zero = step_metrics(s.t, s.y, h, 0.0);
  EXPECT_NEAR(*from_zero.t90 - *m.t90, t_step, 1e-4);
  EXPECT_NEAR(*from_zero.settling_time - *m.settling_time, t_step, 1e-4);
}

TEST(DelayedStep, UnderdampedResponseSteppedLatePeaksAtPiOverWdFromTheStep) {
  const double zeta = 0.3, wn = 10.0, t_step = 0.7;
  const auto s = sample(0.0, 5.0, 1e-4, [&](double t) { return t < t_step ? 0.0 : second_order(t - t_step, zeta, wn); });
  const StepMetrics m = step_metrics(s.t, s.y, Step{t_step, 1.0});
  EXPECT_NEAR(m.overshoot_percent, expected_overshoot(zeta), 1e-3);
  EXPECT_NEAR(m.peak_time, std::numbers::pi / (wn * std::sqrt(1.0 - zeta * zeta)), 1e-4);
  ASSERT_TRUE(m.settling_time);
  EXPECT_NEAR(std::abs(second_order(*m.settling_time, zeta, wn) - 1.0), 0.02, 1e-6);
}

TEST(DelayedStep, StepBetweenSamplesStartsFromTheInterpolatedResponse) {
  // x ramps from 1 to 2 over [0, 1] sampled every 0.5 s; a step at 0.25 starts from
  // x = 1.25 (interpolated) towards 2, so 10 % of h = 0.075 is reached 0.075 s later.
  const std::vector<double> t{0.0, 0.5, 1.0, 2.0};
  const std::vector<double> x{1.0, 1.5, 2.0, 2.0};
  const StepMetrics m = step_metrics(t, x, Step{0.25, 2.0});
  EXPECT_DOUBLE_EQ(m.step_height, 0.75);
  EXPECT_NEAR(*m.t10, 0.075, 1e-12);
  EXPECT_NEAR(*m.t90, 0.675, 1e-12);
}

TEST(DelayedStep, AStepTimeOutsideTheRecordIsRejected) {
  const std::vector<double> t{0.0, 1.0, 2.0};
  const std::vector<double> y{0.0, 1.0, 1.0};
  expect_invalid([&] { (void)step_metrics(t, y, Step{2.0, 1.0}); }, "the step time 2.000000 s is outside the record");
  expect_invalid([&] { (void)step_metrics(t, y, Step{-1.0, 1.0}); }, "outside the record");
}

}  // namespace
}  // namespace blocksim::metrics
