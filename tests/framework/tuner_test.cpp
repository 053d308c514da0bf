// The tuner (framework/studies/tuner.h): finds known optima, of plain functions and of a
// diagram whose objective is known in closed form; a global stage escapes a local
// minimum; infeasible points do not stop it; and tuning the canonical cascade beats
// the paper's gains.
#include "framework/studies/tuner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "framework/studies/objective.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace tuner_test {

using ::testing::HasSubstr;

TunerObjective plain(double (*f)(const std::vector<double>&)) {
  return [f](const std::vector<double>& x) { return std::make_pair(f(x), true); };
}

double bowl(const std::vector<double>& x) {  // minimum 1 at (3, -20)
  return 1 + (x[0] - 3) * (x[0] - 3) + 0.01 * (x[1] + 20) * (x[1] + 20) + 0.05 * (x[0] - 3) * (x[1] + 20);
}

double two_wells(const std::vector<double>& x) {  // local minimum near 0.96, global near -1.04
  return (x[0] * x[0] - 1) * (x[0] * x[0] - 1) + 0.3 * x[0];
}

TEST(Tuner, LocalMethodsFindTheMinimumOfABowl) {
  for (const char* local : {"bobyqa", "sbplx", "neldermead", "cobyla"}) {
    TunerOptions o;
    o.local = local;
    o.max_evals = 400;
    o.xtol = 1e-7;
    TuneResult r = minimize({{"a", -10, 10, 0}, {"b", -100, 100, 50}}, plain(bowl), o);
    EXPECT_NEAR(r.best[0], 3, 1e-3) << local;
    EXPECT_NEAR(r.best[1], -20, 1e-2) << local;
    EXPECT_NEAR(r.best_value, 1, 1e-6) << local;
    EXPECT_TRUE(r.feasible);
    EXPECT_EQ(r.start, (std::vector<double>{0, 50}));
    EXPECT_GT(r.start_value, r.best_value);
    EXPECT_LE(r.evaluations, 400);
  }
}

TEST(Tuner, AGlobalStageEscapesTheLocalMinimumNearTheStart) {
  TunerOptions local_only;
  local_only.max_evals = 100;
  TuneResult l = minimize({{"x", -2, 2, 0.9}}, plain(two_wells), local_only);
  EXPECT_NEAR(l.best[0], 0.96, 0.02);
  for (const char* global : {"direct", "crs2"}) {
    TunerOptions o = local_only;
    o.global = global;
    TuneResult g = minimize({{"x", -2, 2, 0.9}}, plain(two_wells), o);
    EXPECT_NEAR(g.best[0], -1.04, 0.02) << global;
    EXPECT_LT(g.best_value, l.best_value) << global;
    EXPECT_THAT(g.stop_reason, HasSubstr("global: ")) << global;
  }
}

TEST(Tuner, TheRandomisedGlobalStageRepeatsWithTheSameSeed) {
  TunerOptions o;
  o.global = "crs2";
  o.max_evals = 60;
  o.seed = 7;
  auto bowl_fn = plain(bowl);
  TuneResult a = minimize({{"a", -10, 10, 0}, {"b", -100, 100, 50}}, bowl_fn, o);
  TuneResult b = minimize({{"a", -10, 10, 0}, {"b", -100, 100, 50}}, bowl_fn, o);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(Tuner, InfeasiblePointsScoreWorseButDoNotStopTheSearch) {
  int failures = 0;
  TunerObjective f = [&](const std::vector<double>& x) {
    if (x[0] > 1.0) {  // a simulation that fails
      ++failures;
      return std::make_pair(0.0, false);
    }
    return std::make_pair((x[0] - 0.8) * (x[0] - 0.8), true);
  };
  TunerOptions o;
  o.global = "direct";  // DIRECT samples the centre of [-1, 5] and beyond: infeasible
  o.max_evals = 80;
  TuneResult r = minimize({{"x", -1, 5, 0}}, f, o);
  EXPECT_GT(r.infeasible, 0);
  EXPECT_EQ(r.infeasible, failures);
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.best[0], 0.8, 1e-3);
}

TEST(Tuner, BadProblemsAndObjectiveErrorsAreReported) {
  TunerOptions o;
  auto f = plain(bowl);
  EXPECT_THROW(minimize({{"a", 1, 1, 1}, {"b", 0, 1, 0}}, f, o), InputError);
  EXPECT_THROW(minimize({{"a", 0, 1, 2}, {"b", 0, 1, 0}}, f, o), InputError);
  o.local = "newton";
  EXPECT_THROW(minimize({{"a", 0, 1, 0}, {"b", 0, 1, 0}}, f, o), InputError);
  o.local = "bobyqa";
  TunerObjective throws = [](const std::vector<double>& x) -> std::pair<double, bool> {
    if (x[0] > 0.5) throw InputError("bad input at the second point");
    return {x[0], true};
  };
  EXPECT_THROW(minimize({{"a", 0, 1, 0.5}, {"b", 0, 1, 0.5}}, throws, o), InputError);
}

// The LQR cost of the first-order loop, (1 + K^2) / (2 K), is minimal at K = 1.
TEST(Tuner, FindsTheAnalyticOptimumOfAFirstOrderLoop) {
  auto t = DiagramTemplate::load(testing::first_order_loop());
  ObjectiveSpec ise;
  ise.kind = ObjectiveKind::Ise;
  ExperimentObjective objective({{"loop", t, {}, {}, ise, 1.0}}, {"K"}, Combine::Sum, 1);
  TunerObjective f = [&](const std::vector<double>& x) {
    Score s = objective.evaluate(x);
    return std::make_pair(s.total, s.feasible);
  };
  for (const char* local : {"bobyqa", "sbplx"}) {
    TunerOptions o;
    o.local = local;
    o.max_evals = 60;
    o.xtol = 1e-6;
    TuneResult r = minimize({{"K", 0.1, 10, 3}}, f, o);  // start at K = 3: J = 5/3
    EXPECT_NEAR(r.start_value, 10.0 / 6.0, 1e-5);  // trapezoid error (6 h)^2 / 12
    EXPECT_NEAR(r.best[0], 1.0, 1e-3) << local;
    EXPECT_NEAR(r.best_value, 1.0, 1e-6) << local;
  }
}

// A real optimisation on a reduced version of the paper's objective (one mass, the
// first 3 s of the step): a handful of evaluations must beat the Table 1 gains.
TEST(Tuner, TuningTheCanonicalCascadeBeatsThePaperGains) {
  auto t = DiagramTemplate::load(BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml");
  Experiment x;
  x.label = "ML=2.5";
  x.diagram = t;
  x.overrides = {{"ML", "2.5"}};
  x.simulation.t_end = 3.0;
  x.objective.kind = ObjectiveKind::Itae;
  ExperimentObjective objective({x}, {"Kp", "Ki", "Kd"}, Combine::Sum, 2);
  TunerObjective f = [&](const std::vector<double>& p) {
    Score s = objective.evaluate(p);
    return std::make_pair(s.total, s.feasible);
  };
  TunerOptions o;
  o.max_evals = 12;
  TuneResult r = minimize({{"Kp", 10, 400, 126.82}, {"Ki", 0, 400, 99.24}, {"Kd", 0, 40, 16.98}}, f, o);
  ASSERT_TRUE(r.start_feasible);
  EXPECT_EQ(r.start, (std::vector<double>{126.82, 99.24, 16.98}));
  EXPECT_LT(r.best_value, 0.95 * r.start_value);
  EXPECT_LE(r.evaluations, 12);
}

}  // namespace
}  // namespace blocksim
