// The metrics of a run by request (framework/studies/run_metrics.h): which logged
// columns they compare when none are named, where the step is, and the figures of a
// delayed step against the first-order lag's analytic values.
#include "framework/studies/run_metrics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "framework/error.h"

namespace blocksim {
namespace run_metrics_test {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

MetricRequest request(const std::string& set, const std::string& signal = "", const std::string& reference = "") {
  return {set, signal, reference, std::nullopt, std::nullopt};
}

TEST(MetricColumns, AReferenceNamedNameRefJudgesTheColumnName) {
  const MetricRequest q = resolve_metric_columns(request("step"), {"time", "x", "x_ref", "e", "PA"});
  EXPECT_EQ(q.reference, "x_ref");
  EXPECT_EQ(q.signal, "x");
  const MetricRequest r = resolve_metric_columns(request("step"), {"time", "u", "ref_theta", "theta"});
  EXPECT_EQ(r.reference, "ref_theta");
  EXPECT_EQ(r.signal, "theta");
}

TEST(MetricColumns, AReferenceWithOneOtherColumnJudgesThatColumn) {
  for (const std::string ref : {"ref", "Setpoint", "speed_reference"}) {
    const MetricRequest q = resolve_metric_columns(request("tracking"), {"time", ref, "y"});
    EXPECT_EQ(q.reference, ref);
    EXPECT_EQ(q.signal, "y");
  }
}

TEST(MetricColumns, NamedColumnsAreKeptAsGiven) {
  const MetricRequest q = resolve_metric_columns(request("step", "u", "y"), {"time", "u", "y", "x_ref"});
  EXPECT_EQ(q.signal, "u");
  EXPECT_EQ(q.reference, "y");
}

TEST(MetricColumns, NoneOrSeveralCandidatesAreAnErrorListingThem) {
  EXPECT_THAT([] { resolve_metric_columns(request("step"), {"time", "u", "y"}); },
              ThrowsMessage<InputError>(HasSubstr("the step metrics need a reference, and no logged column reads as "
                                                  "one (named ref, setpoint, NAME_ref or ref_NAME; columns: time, u, y)")));
  EXPECT_THAT([] { resolve_metric_columns(request("step"), {"time", "a_ref", "b_ref", "y"}); },
              ThrowsMessage<InputError>(HasSubstr("several logged columns read as one: 'a_ref', 'b_ref'")));
  EXPECT_THAT([] { resolve_metric_columns(request("step"), {"time", "ref", "y", "u"}); },
              ThrowsMessage<InputError>(HasSubstr("it could be any of 'y', 'u': name the signal column")));
}

TEST(MetricColumns, AConstantReferenceTakesNoReferenceColumn) {
  MetricRequest q = request("step");
  q.ref_value = 1.5;
  const MetricRequest r = resolve_metric_columns(q, {"time", "y"});
  EXPECT_EQ(r.reference, "");
  EXPECT_EQ(r.signal, "y");
  q.reference = "y";
  EXPECT_THAT([&] { resolve_metric_columns(q, {"time", "y"}); },
              ThrowsMessage<InputError>(HasSubstr("a reference column ('y') or a constant reference value (1.5), not both")));
}

// time, ref (0 until t_step, then 1) and y, the lag 1 / (tau s + 1) it drives, every
// millisecond to t_end.
SimulationResult delayed_lag_run(double tau, double t_step, double t_end) {
  SimulationResult r;
  r.columns = {"time", "ref", "y"};
  const int n = static_cast<int>(std::lround(t_end / 1e-3));
  for (int k = 0; k <= n; ++k) {
    const double t = k * 1e-3;
    const bool after = k >= static_cast<int>(std::lround(t_step / 1e-3));
    r.values.insert(r.values.end(), {t, after ? 1.0 : 0.0, after ? 1.0 - std::exp(-(t - t_step) / tau) : 0.0});
  }
  return r;
}

std::map<std::string, double> figures(const MetricReport& report) {
  std::map<std::string, double> out;
  for (const auto& [key, value] : report.values)
    if (value) out[key] = *value;
  return out;
}

TEST(MeasureMetrics, ADelayedStepIsFoundAndEveryTimeIsFromIt) {
  const double tau = 0.25, t_step = 0.5, t_end = 4.0;
  const MetricReport report = measure_metrics(request("step"), delayed_lag_run(tau, t_step, t_end));
  EXPECT_TRUE(report.step_found);
  EXPECT_DOUBLE_EQ(report.step.time, t_step);
  EXPECT_EQ(report.request.signal, "y");
  auto m = figures(report);
  // Linear interpolation on a 1 ms grid: within a few microseconds of the exact times.
  EXPECT_NEAR(m["rise_time_s"], std::log(9.0) * tau, 2e-5);
  EXPECT_NEAR(m["settling_time_s"], -std::log(0.02) * tau, 2e-5);
  EXPECT_NEAR(m["peak_time_s"], t_end - t_step, 1e-9);
  EXPECT_EQ(m["overshoot_percent"], 0.0);

  const MetricReport tracking = measure_metrics(request("tracking"), delayed_lag_run(tau, t_step, t_end));
  auto e = figures(tracking);
  const double span = t_end - t_step, decay = std::exp(-span / tau);
  EXPECT_NEAR(e["ise"], tau / 2 * (1 - decay * decay), 1e-6);
  EXPECT_NEAR(e["iae"], tau * (1 - decay), 1e-6);
  EXPECT_NEAR(e["itae"], tau * tau * (1 - (1 + span / tau) * decay), 1e-6);
}

TEST(MeasureMetrics, AGivenStepTimeAndAConstantReference) {
  const double tau = 0.25, t_step = 0.5;
  SimulationResult run = delayed_lag_run(tau, t_step, 4.0);
  MetricRequest q = request("step", "y");
  q.ref_value = 1.0;
  q.step_time = t_step;
  const MetricReport report = measure_metrics(q, run);
  EXPECT_FALSE(report.step_found);
  EXPECT_EQ(report.step.final_value, 1.0);
  EXPECT_NEAR(figures(report)["settling_time_s"], -std::log(0.02) * tau, 2e-5);
  // Against a constant with no step time, the step is at the first sample.
  q.step_time.reset();
  EXPECT_DOUBLE_EQ(measure_metrics(q, run).step.time, 0.0);
  q.step_time = 9.0;
  EXPECT_THAT([&] { measure_metrics(q, run); },
              ThrowsMessage<InputError>(HasSubstr("the step time 9 s is outside the record [0, 4) s")));
}

TEST(MeasureMetrics, AReferenceAlreadySteppedAtTheFirstSampleGivesTheFiguresOfAStepAtZero) {
  // The paper's step: x_ref is at its final value from t = 0 (MODEL.md section 3).
  SimulationResult r;
  r.columns = {"time", "x", "x_ref"};
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 1e-3;
    r.values.insert(r.values.end(), {t, 0.1 * (1 - std::exp(-t / 0.3)), 0.1});
  }
  const MetricReport report = measure_metrics(request("step"), r);
  EXPECT_FALSE(report.step_found);
  EXPECT_EQ(report.step.time, 0.0);
  const auto t = r.column("time"), x = r.column("x");
  const metrics::StepMetrics at_zero = metrics::step_metrics(t, x, 0.1, x.front());
  auto m = figures(report);
  EXPECT_EQ(m["rise_time_s"], *at_zero.rise_time);
  EXPECT_EQ(m["settling_time_s"], *at_zero.settling_time);
  EXPECT_EQ(m["peak_time_s"], at_zero.peak_time);
  const MetricReport tracking = measure_metrics(request("tracking"), r);
  std::vector<double> e(t.size());
  for (size_t i = 0; i < t.size(); ++i) e[i] = 0.1 - x[i];
  EXPECT_EQ(figures(tracking)["itae"], metrics::itae(t, e));
}

}  // namespace
}  // namespace blocksim
