// The tuner in batches gives exactly the sequential tuner's result, for every batch
// size and method (the same points, values, evaluation count, progress sequence),
// and with batches it needs fewer passes than evaluations: the speculation finds the
// points that do not depend on the values before them.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/cluster/batched_minimize.h"

namespace blocksim::cluster {
namespace batched_minimize_test {

// A curved valley with its minimum at (1, 2), infeasible where x0 + x1 > 5.5.
std::pair<double, bool> valley(const std::vector<double>& x) {
  double a = x[0] - 1, b = x[1] - 2 - 0.3 * a * a;
  return {a * a + 10 * b * b + 0.1 * std::sin(5 * x[0]), x[0] + x[1] <= 5.5};
}

struct Trace {
  std::vector<std::vector<double>> points;
  std::vector<double> values;
};

TunerOptions options_for(const std::string& global, const std::string& local, Trace& trace) {
  TunerOptions o;
  o.global = global;
  o.local = local;
  o.max_evals = 60;
  o.seed = 7;
  o.progress = [&trace](const TunerProgress& p) {
    trace.points.push_back(p.x);
    trace.values.push_back(p.value);
  };
  return o;
}

TEST(BatchedMinimize, EveryBatchSizeGivesTheSequentialResult) {
  const std::vector<TunedParameter> params{{"a", -2, 4, 0.5}, {"b", -1, 5, 0.0}};
  for (auto [global, local] : {std::pair{"", "bobyqa"}, std::pair{"direct", "bobyqa"}, std::pair{"crs2", "sbplx"},
                               std::pair{"", "neldermead"}}) {
    Trace sequential;
    TuneResult expected = minimize(params, valley, options_for(global, local, sequential));
    for (size_t batch : {1u, 2u, 5u, 16u}) {
      Trace batched;
      BatchStats stats;
      int largest = 0;
      BatchObjective f = [&](const std::vector<std::vector<double>>& points) {
        largest = std::max(largest, static_cast<int>(points.size()));
        std::vector<std::pair<double, bool>> v;
        for (const auto& p : points) v.push_back(valley(p));
        return v;
      };
      TuneResult r = minimize_in_batches(params, f, options_for(global, local, batched), batch, &stats);
      SCOPED_TRACE(std::string(global) + "+" + local + ", batch " + std::to_string(batch));
      EXPECT_EQ(r.best, expected.best);
      EXPECT_EQ(r.best_value, expected.best_value);
      EXPECT_EQ(r.evaluations, expected.evaluations);
      EXPECT_EQ(r.infeasible, expected.infeasible);
      EXPECT_EQ(r.stop_reason, expected.stop_reason);
      EXPECT_EQ(batched.points, sequential.points);
      EXPECT_EQ(batched.values, sequential.values);
      EXPECT_LE(largest, static_cast<int>(batch));
      EXPECT_GE(stats.evaluated, expected.evaluations);
      if (batch > 1) {
        EXPECT_LT(stats.passes, expected.evaluations) << "no point was found ahead";
      }
    }
  }
}

TEST(BatchedMinimize, DirectsPointsComeInBatches) {
  const std::vector<TunedParameter> params{{"a", -2, 4, 0.5}, {"b", -1, 5, 0.0}};
  TunerOptions o;
  o.global = "direct";
  o.max_evals = 80;
  o.global_evals = 79;
  BatchStats stats;
  BatchObjective f = [](const std::vector<std::vector<double>>& points) {
    std::vector<std::pair<double, bool>> v;
    for (const auto& p : points) v.push_back(valley(p));
    return v;
  };
  minimize_in_batches(params, f, o, 8, &stats);
  // DIRECT's new points of an iteration are known before their values: most of a
  // batch is useful, so far fewer passes than the 80 evaluations.
  EXPECT_LT(stats.passes, 40);
}

TEST(BatchedMinimize, AnErrorOfTheObjectiveEndsTheSearch) {
  const std::vector<TunedParameter> params{{"a", -2, 4, 0.5}, {"b", -1, 5, 0.0}};
  BatchObjective f = [](const std::vector<std::vector<double>>&) -> std::vector<std::pair<double, bool>> {
    throw std::runtime_error("disk full");
  };
  EXPECT_THROW(minimize_in_batches(params, f, TunerOptions{}, 4), std::runtime_error);
}

}  // namespace
}  // namespace blocksim::cluster
