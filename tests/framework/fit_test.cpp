// blocksim fit's numerics: the uncertainty of a linear regression against its
// closed form, the data file's contract, the travel metrics, and the whole fit on
// synthetic data from the shipped first-order lag (known parameters, seeded noise)
// recovering the parameters within two reported standard errors; a gain pair that
// only appears as a product is flagged as not identifiable.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "framework/error.h"
#include "framework/io/parameter_file.h"
#include "framework/studies/fit.h"
#include "framework/studies/measured_data.h"
#include "framework/studies/metrics.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace fit_test {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kLag = BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml";

// y = a + b t at t = 0, 1, 2, 3: J = [1 t], J^T J = [[4, 6], [6, 14]], its inverse
// [[0.7, -0.3], [-0.3, 0.2]]; with residuals (0.1, -0.2, 0.2, -0.1), S = 0.1 and
// s^2 = S / (4 - 2) = 0.05.
TEST(FitUncertainty, LinearRegressionMatchesTheClosedForm) {
  std::vector<double> J{1, 0, 1, 1, 1, 2, 1, 3};
  FitUncertainty u = fit_uncertainty(J, {0.1, -0.2, 0.2, -0.1}, 2);
  EXPECT_NEAR(u.residual_variance, 0.05, 1e-15);
  EXPECT_NEAR(u.standard_errors[0], std::sqrt(0.05 * 0.7), 1e-12);
  EXPECT_NEAR(u.standard_errors[1], std::sqrt(0.05 * 0.2), 1e-12);
  EXPECT_NEAR(u.correlation[0][1], -0.3 / std::sqrt(0.7 * 0.2), 1e-12);
  EXPECT_NEAR(u.correlation[1][0], u.correlation[0][1], 1e-15);
  EXPECT_NEAR(u.correlation[0][0], 1.0, 1e-12);
  EXPECT_EQ(u.unidentifiable, (std::vector<bool>{false, false}));
  EXPECT_TRUE(u.weak_directions.empty());
}

// A parameter the residuals do not depend on, and two whose columns are equal.
TEST(FitUncertainty, ZeroAndEqualColumnsAreFlagged) {
  FitUncertainty zero = fit_uncertainty({1, 0, 2, 0, 3, 0}, {0.1, 0.1, -0.1}, 2);
  EXPECT_EQ(zero.unidentifiable, (std::vector<bool>{false, true}));
  EXPECT_TRUE(std::isinf(zero.standard_errors[1]));
  EXPECT_TRUE(std::isfinite(zero.standard_errors[0]));

  FitUncertainty pair = fit_uncertainty({1, 2, 5, 2, 4, 1, 3, 6, 2}, {0.1, -0.1, 0.05}, 3);
  EXPECT_EQ(pair.unidentifiable, (std::vector<bool>{true, true, false}));
  ASSERT_EQ(pair.weak_directions.size(), 1u);
  EXPECT_NEAR(std::abs(pair.weak_directions[0].components[0]), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(pair.weak_directions[0].components[0], -pair.weak_directions[0].components[1], 1e-9);
}

TEST(MeasuredData, ReadsColumnsAndReportsBadRowsWithTheirLine) {
  auto good = testing::write_file("data_good.csv", "# lab run 3\ntime, \"pos_m\",p\n0,1,2\n0.5,2,4\n\n1.5,3,8\n");
  MeasuredData d = MeasuredData::read(good);
  EXPECT_EQ(d.columns(), (std::vector<std::string>{"time", "pos_m", "p"}));
  EXPECT_EQ(d.time(), (std::vector<double>{0, 0.5, 1.5}));
  EXPECT_EQ(d.column("p"), (std::vector<double>{2, 4, 8}));
  EXPECT_THAT([&] { d.column("pos"); }, ThrowsMessage<InputError>(HasSubstr("did you mean 'pos_m'")));

  auto bad_number = testing::write_file("data_bad.csv", "time,x\n0,1\n1,abc\n");
  EXPECT_THAT([&] { MeasuredData::read(bad_number); },
              ThrowsMessage<InputError>(HasSubstr("data_bad.csv:3: error: column 'x': 'abc' is not a finite number")));
  auto backwards = testing::write_file("data_back.csv", "time,x\n0,1\n1,2\n1,3\n");
  EXPECT_THAT([&] { MeasuredData::read(backwards); },
              ThrowsMessage<InputError>(HasSubstr("data_back.csv:4: error: time must increase strictly")));
  auto short_row = testing::write_file("data_short.csv", "time,x\n0\n");
  EXPECT_THAT([&] { MeasuredData::read(short_row); }, ThrowsMessage<InputError>(HasSubstr(":2: error: 1 values, expected 2")));
  auto no_time = testing::write_file("data_notime.csv", "t,x\n0,1\n");
  EXPECT_THAT([&] { MeasuredData::read(no_time); }, ThrowsMessage<InputError>(HasSubstr("no time column 'time'")));
}

TEST(MeasuredData, InterpolatesLinearlyBetweenSamples) {
  std::vector<double> t{0, 1, 3}, y{0, 2, 0};
  EXPECT_EQ(interpolate_linear(t, y, std::vector<double>{0, 0.25, 1, 2, 3}),
            (std::vector<double>{0, 0.5, 2, 1, 0}));
  EXPECT_THROW(interpolate_linear(t, y, std::vector<double>{3.5}), std::invalid_argument);
}

// Up from 0.25 to 0.5 at 1 m/s from t = 0.1, held, down to 0 at 0.5 m/s from t = 1:
// band 0.01 m; extension from 0.11 to 0.34 s, retraction from 1.02 to 1.98 s.
TEST(TravelMetrics, TimesTheStrokeBetweenItsBands) {
  std::vector<double> t, x;
  for (int i = 0; i <= 3000; ++i) {
    double ti = i * 1e-3;
    t.push_back(ti);
    double up = std::clamp(0.25 + (ti - 0.1), 0.25, 0.5);
    x.push_back(ti < 1 ? up : std::max(0.0, 0.5 - 0.5 * (ti - 1)));
  }
  metrics::TravelMetrics m = metrics::travel_metrics(t, x);
  ASSERT_TRUE(m.extend_time && m.retract_time);
  EXPECT_NEAR(*m.extend_time, 0.34 - 0.11, 2e-3);
  EXPECT_NEAR(*m.retract_time, 1.98 - 1.02, 3e-3);
}

// Samples of y every 0.05 s from the lag with K = 2, tau = 0.5 plus N(0, 0.02) noise.
std::string synthetic_lag_data(const DiagramTemplate& lag, const std::string& name) {
  RunOutcome truth = lag.run({{"K", "2"}, {"tau", "0.5"}});
  std::vector<double> t = truth.result.column("time"), y = truth.result.column("y");
  std::mt19937 random(20261217);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::string csv = "time,y_measured\n";
  for (size_t i = 0; i < t.size(); i += 5) csv += format_number(t[i]) + "," + format_number(y[i] + noise(random)) + "\n";
  return testing::write_file(name, csv);
}

// The lag fitted to its own synthetic data, written to `file`.
FitExperiment lag_experiment(const std::string& file) {
  auto lag = DiagramTemplate::load(kLag);
  FitExperiment x;
  x.label = "lag";
  x.diagram = lag;
  x.data = std::make_shared<const MeasuredData>(MeasuredData::read(synthetic_lag_data(*lag, file)));
  x.matches = {{"y", "y_measured", 0.02}};
  return x;
}

TEST(Fit, RecoversTheLagsParametersWithinTwoStandardErrors) {
  FitExperiment x = lag_experiment("lag_data.csv");
  FitOptions o;
  o.jobs = 2;
  FitResult r = fit({x}, {{"K", 0.5, 5, 1.2}, {"tau", 0.05, 3, 1.0}}, o);
  ASSERT_TRUE(r.ok) << r.stop_reason;
  const FitUncertainty& u = r.uncertainty;
  EXPECT_LT(std::abs(r.estimate[0] - 2.0), 2 * u.standard_errors[0]) << r.estimate[0] << " +- " << u.standard_errors[0];
  EXPECT_LT(std::abs(r.estimate[1] - 0.5), 2 * u.standard_errors[1]) << r.estimate[1] << " +- " << u.standard_errors[1];
  // The noise is what is left: s close to 1 (residuals in units of the 0.02 noise).
  EXPECT_NEAR(std::sqrt(u.residual_variance), 1.0, 0.2);
  // 81 samples of 0.02 noise fix K to a few thousandths.
  EXPECT_GT(u.standard_errors[0], 1e-4);
  EXPECT_LT(u.standard_errors[0], 2e-2);
  EXPECT_EQ(u.unidentifiable, (std::vector<bool>{false, false}));
  EXPECT_LT(r.cost, 0.01 * r.start_cost);
}

// K1 and K2 only appear as K1 K2: the data fix their product, not each.
TEST(Fit, FlagsTwoGainsThatOnlyAppearAsAProduct) {
  auto lag = DiagramTemplate::load(kLag);
  auto data = std::make_shared<const MeasuredData>(MeasuredData::read(synthetic_lag_data(*lag, "pair_data.csv")));
  auto pair = DiagramTemplate::load(testing::write_file("gain_pair.xml", R"xml(<?xml version="1.0"?>
<diagram name="gain_pair" version="1">
  <parameters>
    <param name="K1" value="1"/>
    <param name="K2" value="1"/>
    <param name="tau" value="0.5"/>
  </parameters>
  <block type="Step" name="u" time="0.5" final="1"/>
  <block type="Gain" name="first" K="K1"/>
  <block type="Gain" name="second" K="K2"/>
  <block type="TransferFunction" name="lag" num="1" den="tau, 1"/>
  <connect from="u" to="first"/>
  <connect from="first" to="second"/>
  <connect from="second" to="lag"/>
  <log signal="lag" as="y"/>
  <simulation t_end="4" solver="cvode-bdf" rtol="1e-6" output_interval="1e-2"/>
</diagram>
)xml"));
  FitExperiment x;
  x.label = "pair";
  x.diagram = pair;
  x.data = data;
  x.matches = {{"y", "y_measured", 0.02}};
  FitOptions o;
  o.jobs = 2;
  o.max_iterations = 15;
  FitResult r = fit({x}, {{"K1", 0.2, 5, 0.8}, {"K2", 0.2, 5, 1.5}, {"tau", 0.05, 3, 1.0}}, o);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.estimate[0] * r.estimate[1], 2.0, 0.05);  // the product is determined
  EXPECT_EQ(r.uncertainty.unidentifiable, (std::vector<bool>{true, true, false}));
  ASSERT_EQ(r.uncertainty.weak_directions.size(), 1u);
  EXPECT_LT(r.uncertainty.weak_directions[0].singular_value, 1e-2);
  EXPECT_LT(std::abs(r.estimate[2] - 0.5), 2 * r.uncertainty.standard_errors[2]);
}

// A run that fails scores the failure residual; the fit goes on from the start.
TEST(Fit, AFailingRunIsAFiniteResidualNotACrash) {
  FitExperiment x = lag_experiment("fail_data.csv");
  ExperimentResiduals bad = evaluate_fit_experiment(x, {"tau"}, {0.0}, 1e3);
  EXPECT_FALSE(bad.ok);
  EXPECT_FALSE(bad.error.empty());
  EXPECT_EQ(bad.values, std::vector<double>(residual_count(x), 1e3));
}

TEST(Fit, RejectsBadProblemsBeforeRunning) {
  FitExperiment x = lag_experiment("bad_data.csv");
  x.matches = {{"y", "nope", 0.02}};
  EXPECT_THAT([&] { fit({x}, {{"K", 0.5, 5, 1}}, {}); }, ThrowsMessage<InputError>(HasSubstr("no column 'nope'")));
  x.matches = {{"why", "y_measured", 0.02}};
  EXPECT_THAT([&] { fit({x}, {{"K", 0.5, 5, 1}}, {}); },
              ThrowsMessage<InputError>(HasSubstr("needs a logged column 'why'")));
  x.matches = {{"y", "y_measured", 0.02}};
  EXPECT_THAT([&] { fit({x}, {{"Kay", 0.5, 5, 1}}, {}); }, ThrowsMessage<InputError>(HasSubstr("Kay")));
  x.simulation.t_end = 2.0;
  EXPECT_THAT([&] { fit({x}, {{"K", 0.5, 5, 1}}, {}); },
              ThrowsMessage<InputError>(HasSubstr("outside the simulated span")));
}

}  // namespace
}  // namespace blocksim
