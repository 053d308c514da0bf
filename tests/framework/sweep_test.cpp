// Sweeps (framework/studies/sweep.h): the plan is the grid in order times the samples,
// results are identical for one and two threads, Monte Carlo with a seed repeats,
// samples follow their distributions, and failed runs are rows, not crashes.
#include "framework/studies/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "framework/studies/run_metrics.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace sweep_test {

using ::testing::HasSubstr;

std::string csv_of(const SweepSpec& spec, const std::vector<SweepRow>& rows, const std::string& name) {
  std::string path = (testing::scratch_dir() / name).string();
  write_sweep_csv(path, spec, rows);
  return testing::read_file(path);
}

TEST(Sweep, PlanIsTheGridInOrderTimesTheSamples) {
  SweepSpec s;
  s.grid = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
  auto runs = plan_sweep(s);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].values, (Overrides{{"a", "1"}, {"b", "x"}}));
  EXPECT_EQ(runs[1].values, (Overrides{{"a", "1"}, {"b", "y"}}));
  EXPECT_EQ(runs[5].values, (Overrides{{"a", "2"}, {"b", "z"}}));
  s.monte_carlo = 4;
  s.distributions = {{"c", Distribution::Kind::Uniform, 0, 1}};
  runs = plan_sweep(s);
  ASSERT_EQ(runs.size(), 24u);
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, i);
  // Common random numbers: sample j is the same at every grid point.
  EXPECT_EQ(runs[1].values[2], runs[5].values[2]);
  EXPECT_EQ(runs[1].values[2], runs[21].values[2]);
  EXPECT_EQ(plan_sweep(SweepSpec{}).size(), 1u);
}

TEST(Sweep, SamplesFollowTheirDistributionsAndRepeatWithTheSeed) {
  SweepSpec s;
  s.monte_carlo = 20000;
  s.seed = 42;
  s.distributions = {{"n", Distribution::Kind::Normal, 5, 2}, {"u", Distribution::Kind::Uniform, -1, 3}};
  auto runs = plan_sweep(s);
  double sn = 0, sn2 = 0, su = 0, umin = 1e9, umax = -1e9;
  for (const auto& r : runs) {
    double n = std::stod(r.values[0].second), u = std::stod(r.values[1].second);
    sn += n, sn2 += n * n, su += u;
    umin = std::min(umin, u), umax = std::max(umax, u);
  }
  double N = static_cast<double>(runs.size());
  EXPECT_NEAR(sn / N, 5, 0.05);
  EXPECT_NEAR(std::sqrt(sn2 / N - (sn / N) * (sn / N)), 2, 0.05);
  EXPECT_NEAR(su / N, 1, 0.03);
  EXPECT_GE(umin, -1);
  EXPECT_LT(umax, 3);
  auto again = plan_sweep(s);
  for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].values, again[i].values);
  s.seed = 43;
  EXPECT_NE(plan_sweep(s)[0].values, runs[0].values);
}

TEST(Sweep, ResultsAreIdenticalForOneAndTwoThreads) {
  auto t = DiagramTemplate::load(BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml");
  SweepSpec s;
  s.grid = {{"ML", {"2.5", "5", "8"}}};
  s.monte_carlo = 2;
  s.seed = 3;
  s.distributions = {{"plant/Cf", Distribution::Kind::Uniform, 0.6, 0.8}};
  s.metrics = "step";
  s.simulation.t_end = 1.5;
  s.jobs = 1;
  auto one = run_sweep(*t, s);
  s.jobs = 2;
  auto two = run_sweep(*t, s);
  ASSERT_EQ(one.size(), 6u);
  for (const auto& r : one) EXPECT_EQ(r.status, "ok") << r.message;
  std::string a = csv_of(s, one, "one.csv"), b = csv_of(s, two, "two.csv");
  EXPECT_EQ(a, b);
  EXPECT_THAT(a, HasSubstr("run,ML,plant/Cf,status,error,rise_time,settling_time,overshoot_percent,"
                           "steady_state_error,peak_time,steps,rhs_evals"));
  // And each row is what a single run gives.
  RunOutcome single = t->run(one[3].run.values, s.simulation);
  auto m = metric_values("step", single.result, "x", "x_ref");
  EXPECT_EQ(one[3].metrics, m);
  EXPECT_EQ(one[3].stats.steps, single.result.stats.steps);
}

TEST(Sweep, FailedRunsAreRowsThatSayWhy) {
  auto t = DiagramTemplate::load(testing::fails_above_one());
  SweepSpec s;
  s.grid = {{"a", {"0.5", "1.5", "(", "0.25"}}};
  s.metrics = "tracking";
  s.signal = "e";
  s.reference = "e";
  s.jobs = 2;
  auto rows = run_sweep(*t, s);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].status, "ok");
  EXPECT_EQ(rows[1].status, "failed");
  EXPECT_THAT(rows[1].message, HasSubstr("non-finite"));
  EXPECT_EQ(rows[2].status, "error");
  EXPECT_THAT(rows[2].message, HasSubstr("parameter 'a'"));
  EXPECT_EQ(rows[3].status, "ok");
  EXPECT_FALSE(rows[1].metrics[0]);
  std::string csv = csv_of(s, rows, "failed.csv");
  EXPECT_THAT(csv, HasSubstr("\n1,1.5,failed,"));
  EXPECT_THAT(csv, HasSubstr("\n3,0.25,ok,,0,"));  // e - e: zero error
}

}  // namespace
}  // namespace blocksim
