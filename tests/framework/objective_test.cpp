// Objectives (framework/studies/objective.h): the integral measures are those of
// framework/studies/metrics.h over the logged error, the step-spec penalty is zero inside
// the limits and grows with the excess, and an experiment objective turns failed
// runs into infeasible scores instead of errors.
#include "framework/studies/objective.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "framework/studies/metrics.h"
#include "framework/studies/run_metrics.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace objective_test {

using ::testing::HasSubstr;

// time, e, x, x_ref of a first-order step response x = 1 - exp(-t/tau) (+ overshoot bump).
SimulationResult step_result(double tau, double bump = 0.0, double t_end = 10.0) {
  SimulationResult r;
  r.columns = {"time", "e", "x", "x_ref"};
  for (int i = 0; i <= 10000; ++i) {
    double t = t_end * i / 10000.0;
    double x = 1 - std::exp(-t / tau) + bump * t * std::exp(-t);
    r.values.insert(r.values.end(), {t, 1 - x, x, 1.0});
  }
  return r;
}

TEST(Objective, IntegralMeasuresAreTheMetricsOfTheErrorColumn) {
  SimulationResult r = step_result(0.5);
  auto t = r.column("time"), e = r.column("e");
  ObjectiveSpec s;
  s.kind = ObjectiveKind::Ise;
  EXPECT_DOUBLE_EQ(objective_value(s, r), metrics::ise(t, e));
  EXPECT_NEAR(objective_value(s, r), 0.25, 1e-6);  // integral of exp(-2t/tau) = tau/2
  s.kind = ObjectiveKind::Iae;
  EXPECT_NEAR(objective_value(s, r), 0.5, 1e-6);  // tau
  s.kind = ObjectiveKind::Itae;
  EXPECT_NEAR(objective_value(s, r), 0.25, 1e-6);  // tau^2
  s.kind = ObjectiveKind::Rmse;
  EXPECT_NEAR(objective_value(s, r), std::sqrt(0.25 / 10), 1e-6);
}

TEST(Objective, StepSpecIsZeroInsideTheLimitsAndGrowsWithTheExcess) {
  ObjectiveSpec s;
  s.kind = ObjectiveKind::StepSpec;
  s.limits = {10.0, 2.0, 1e-3};
  // tau = 0.25: settles (2 %) at 0.98 s, no overshoot, no steady-state error.
  EXPECT_EQ(objective_value(s, step_result(0.25)), 0.0);
  // tau = 1: settles at 3.9 s, about 0.96 above the 2 s limit.
  double slow = objective_value(s, step_result(1.0));
  EXPECT_NEAR(slow, std::log(50.0) / 2.0 - 1.0, 0.01);
  // A bump overshoots: penalised, the more the bigger.
  double small = objective_value(s, step_result(0.25, 1.0)), big = objective_value(s, step_result(0.25, 2.0));
  EXPECT_GT(small, 0.0);
  EXPECT_GT(big, small);
  // Tighter limits cost more.
  s.limits.settling_time = 1.0;
  EXPECT_GT(objective_value(s, step_result(1.0)), slow);
}

TEST(Objective, AMissingColumnIsAnInputErrorListingTheColumns) {
  ObjectiveSpec s;
  s.error = "err";
  try {
    objective_value(s, step_result(1.0));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no logged column 'err' for objective itae (columns: time, e, x, x_ref)"));
  }
  EXPECT_THAT([] { parse_objective_kind("ise2"); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("unknown objective 'ise2' (ise, iae, itae, rmse, step-spec)")));
  EXPECT_EQ(parse_objective_kind("step-spec"), ObjectiveKind::StepSpec);
}

TEST(Objective, SweepMetricsAreNamedAndComplete) {
  SimulationResult r = step_result(0.25);
  auto names = metric_names("step");
  auto values = metric_values("step", r, "x", "x_ref");
  ASSERT_EQ(names.size(), values.size());
  EXPECT_NEAR(*values[1], 0.25 * std::log(50.0), 2e-3);  // settling time
  auto tracking = metric_values("tracking", r, "x", "x_ref");
  ASSERT_EQ(tracking.size(), metric_names("tracking").size());
  EXPECT_NEAR(*tracking[1], 0.125, 1e-6);  // ISE of x_ref - x
  EXPECT_THAT([] { metric_names("steps"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("unknown metric set 'steps' (step, tracking, travel)")));
  EXPECT_THAT([&] { metric_values("step", r, "y", "x_ref"); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("no logged column 'y' for the step metrics (columns: time, e, x, x_ref)")));
}

TEST(ExperimentObjective, CombinesExperimentsBySumOrWorstCase) {
  auto t = DiagramTemplate::load(testing::first_order_loop());
  ObjectiveSpec ise;
  ise.kind = ObjectiveKind::Ise;
  std::vector<Experiment> xs{{"x0=1", t, {{"x0", "1"}}, {}, ise, 1.0}, {"x0=2", t, {{"x0", "2"}}, {}, ise, 0.5}};
  // J(K) = x0^2 (1 + K^2) / (2 K): at K = 2, 1.25 and 5 (weighted 2.5).
  Score sum = ExperimentObjective(xs, {"K"}, Combine::Sum, 2).evaluate({2.0});
  ASSERT_TRUE(sum.feasible);
  EXPECT_NEAR(sum.experiments[0].value, 1.25, 1e-5);
  EXPECT_NEAR(sum.experiments[1].value, 5.0, 2e-5);
  EXPECT_NEAR(sum.total, 1.25 + 2.5, 2e-5);
  Score worst = ExperimentObjective(xs, {"K"}, Combine::Max, 1).evaluate({2.0});
  EXPECT_NEAR(worst.total, 2.5, 2e-5);
}

TEST(ExperimentObjective, AFailedRunIsInfeasibleNotAnError) {
  auto t = DiagramTemplate::load(testing::fails_above_one());
  ObjectiveSpec ise;
  ise.kind = ObjectiveKind::Ise;
  ExperimentObjective f({{"only", t, {}, {}, ise, 1.0}}, {"a"}, Combine::Sum, 1);
  Score ok = f.evaluate({0.5});
  EXPECT_TRUE(ok.feasible);
  EXPECT_NEAR(ok.total, 2.0, 1e-9);  // (1/sqrt(0.5))^2 over 1 s
  Score bad = f.evaluate({1.5});
  EXPECT_FALSE(bad.feasible);
  EXPECT_THAT(bad.experiments[0].error, HasSubstr("solver failed"));
  EXPECT_THAT(bad.experiments[0].error, HasSubstr("non-finite"));
}

}  // namespace
}  // namespace blocksim
