// The simulation loop: discontinuities, non-finite values, output times.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/error.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace simulation_test {

using ::testing::HasSubstr;

class PerSolver : public ::testing::TestWithParam<std::string> {
 protected:
  SimulationOptions options(double t_end, double interval = 1e-3) const {
    SimulationOptions o;
    o.t_end = t_end;
    o.output_interval = interval;
    o.solver.method = parse_choice<SolverMethod>(GetParam());
    return o;
  }
};

// Step 0 -> 1 at 0.1 s into an Integrator: y = 0 up to 0.1, then t - 0.1.
std::unique_ptr<CompiledModel> step_into_integrator() {
  Diagram d("edge");
  d.add("Step", "u", {{"time", "0.1"}, {"initial", "0"}, {"final", "1"}});
  d.add("Integrator", "x");
  d.connect("u", "x");
  d.log("u", "u");
  d.log("x", "x");
  return compile(std::move(d));
}

TEST_P(PerSolver, StepEdgeIsExactOnBothSidesAndRestartsTheSolver) {
  auto model = step_into_integrator();
  SimulationResult r = simulate(*model, options(0.2));
  ASSERT_FALSE(r.failure) << *r.failure;
  std::vector<double> t = r.column("time"), u = r.column("u"), x = r.column("x");
  ASSERT_EQ(t.size(), 201u);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_DOUBLE_EQ(t[i], static_cast<double>(i) * 1e-3);
    // The source is exact on the grid: 0 before the edge, 1 from it on.
    EXPECT_EQ(u[i], t[i] < 0.1 ? 0.0 : 1.0) << "t = " << t[i];
    // The state neither starts rising before the edge nor lags after it: an
    // integrator of a constant is exact for every method, so only a smeared edge
    // (an RHS evaluated across it) would show here.
    EXPECT_NEAR(x[i], std::max(0.0, t[i] - 0.1), 1e-9) << "t = " << t[i];
  }
  EXPECT_GE(r.stats.restarts, 1);
}

TEST_P(PerSolver, EveryKinkOfARampRestarts) {
  // Ramp kinks at 0.05; the Step jumps at 0.12 and 0.15 (two Steps): three restarts.
  Diagram d;
  d.add("Ramp", "r", {{"start", "0.05"}, {"slope", "2"}});
  d.add("Step", "s1", {{"time", "0.12"}});
  d.add("Step", "s2", {{"time", "0.15"}, {"final", "-1"}});
  d.add("Sum", "sum", {{"signs", "+++"}});
  d.add("Integrator", "x");
  d.connect("r", "sum.in1");
  d.connect("s1", "sum.in2");
  d.connect("s2", "sum.in3");
  d.connect("sum", "x");
  d.log("x", "x");
  auto model = compile(std::move(d));
  EXPECT_EQ(model->discontinuities(0, 0.2), (std::vector<double>{0.05, 0.12, 0.15}));
  SimulationOptions o = options(0.2);
  o.solver.rtol = 1e-10;  // CVODE restarts at order 1: keep its error on the quadratic small
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(r.stats.restarts, 3);
  std::vector<double> t = r.column("time"), x = r.column("x");
  for (size_t i = 0; i < t.size(); ++i) {
    double ti = t[i];
    double exact = std::pow(std::max(0.0, ti - 0.05), 2) + std::max(0.0, ti - 0.12) - std::max(0.0, ti - 0.15);
    EXPECT_NEAR(x[i], exact, 1e-8) << "t = " << ti;
  }
}

TEST_P(PerSolver, NanStopsTheRunNamingBlockPortAndTimeAndKeepsTheRows) {
  // sqrt of a ramp that turns negative at 0.05: NaN for every t > 0.05.
  Diagram d("nan");
  d.add("Ramp", "r", {{"start", "0.05"}, {"slope", "-1"}});
  d.add("Fcn", "root", {{"expr", "sqrt(u)"}});
  d.add("Integrator", "x");
  d.connect("r", "root");
  d.connect("root", "x");
  d.log("root", "root");
  d.log("x", "x");
  auto model = compile(std::move(d));
  SimulationResult r = simulate(*model, options(0.2));
  ASSERT_TRUE(r.failure);
  EXPECT_THAT(*r.failure, HasSubstr("non-finite output 'root.y'"));
  EXPECT_THAT(*r.failure, HasSubstr("at t = 0.05"));
  // CVODE fails at the restart time; RK4 at the first stage past it (0.05 + h/2).
  EXPECT_GE(r.failure_time, 0.05);
  EXPECT_LE(r.failure_time, 0.05 + 1e-4);
  // Every row up to the failure is there, and nothing after it.
  std::vector<double> t = r.column("time"), root = r.column("root");
  ASSERT_EQ(t.size(), 51u);
  EXPECT_DOUBLE_EQ(t.back(), 0.05);
  for (double v : root) EXPECT_EQ(v, 0.0);
}

TEST(Simulation, NanInADiagramWithoutStatesIsReportedOnceWithItsRows) {
  Diagram d("nan");
  d.add("Ramp", "r", {{"start", "0.005"}, {"slope", "-1"}});
  d.add("Fcn", "root", {{"expr", "sqrt(u)"}});
  d.connect("r", "root");
  d.log("root", "root");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = 0.01;
  SimulationResult r = simulate(*model, o);
  ASSERT_TRUE(r.failure);
  EXPECT_THAT(*r.failure, ::testing::MatchesRegex("non-finite output 'root\\.y' = -?nan at t = 0\\.006"));
  EXPECT_DOUBLE_EQ(r.failure_time, 0.006);
  EXPECT_EQ(r.rows(), 6u);  // 0 .. 0.005
}

TEST_P(PerSolver, OverflowToInfinityStopsTheRunNamingThePort) {
  // x' = 10 x from 1: x = e^(10 t), and exp(x) overflows once x > ln(DBL_MAX) = 709.78,
  // at t = ln(709.78)/10 = 0.6565.
  Diagram d("blowup");
  d.add("Integrator", "x", {{"x0", "1"}});
  d.add("Gain", "k", {{"K", "10"}});
  d.add("Fcn", "big", {{"expr", "exp(u)"}});
  d.connect("x", "k");
  d.connect("k", "x");
  d.connect("x", "big");
  d.log("x", "x");
  auto model = compile(std::move(d));
  SimulationOptions o = options(2.0, 1e-2);
  o.solver.max_steps = 20000;
  SimulationResult r = simulate(*model, o);
  ASSERT_TRUE(r.failure);
  EXPECT_THAT(*r.failure, ::testing::ContainsRegex("^non-finite output 'big.y' = inf at t = 0\\.66"));
  // big.y reaches no state, so the right-hand sides (which scan only the
  // derivatives) do not see it: the first row after the overflow does.
  const double t_overflow = std::log(std::log(std::numeric_limits<double>::max())) / 10;
  EXPECT_GT(r.failure_time, t_overflow);
  EXPECT_NEAR(r.failure_time, 0.66, 1e-12);
  // The rows before the failure are all there, and correct.
  std::vector<double> t = r.column("time"), x = r.column("x");
  ASSERT_EQ(t.size(), 66u);  // 0, 0.01, ..., 0.65
  EXPECT_NEAR(t.back(), 0.65, 1e-12);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(x[i] / std::exp(10 * t[i]), 1.0, 1e-4) << t[i];
}

TEST_P(PerSolver, OutputTimesGiveExactlyThoseRows) {
  auto model = step_into_integrator();
  SimulationOptions o = options(1.0);
  o.output_times = {0.5, 0.05, 0.1, 1.0, 0.1000001, 0.0};
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  std::vector<double> t = r.column("time"), x = r.column("x");
  EXPECT_EQ(t, (std::vector<double>{0.0, 0.05, 0.1, 0.1000001, 0.5, 1.0}));
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(x[i], std::max(0.0, t[i] - 0.1), 1e-9) << t[i];
}

INSTANTIATE_TEST_SUITE_P(Methods, PerSolver, ::testing::Values("cvode-bdf", "cvode-adams", "rk4"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(OutputTimes, GridEndsExactlyAtTEnd) {
  SimulationOptions o;
  o.t_end = 0.0105;
  o.output_interval = 1e-3;
  std::vector<double> t = output_times(o);
  ASSERT_EQ(t.size(), 12u);
  EXPECT_DOUBLE_EQ(t[10], 0.010);
  EXPECT_EQ(t.back(), 0.0105);
  o.t_end = 0.01;
  t = output_times(o);
  ASSERT_EQ(t.size(), 11u);
  EXPECT_EQ(t.back(), 0.01);
}

TEST(OutputTimes, ListedTimesAreSortedAndDeduplicated) {
  SimulationOptions o;
  o.t_end = 2;
  o.output_times = {2, 1, 1, 0.5};
  EXPECT_EQ(output_times(o), (std::vector<double>{0.5, 1, 2}));
}

TEST(OutputTimes, BadOptionsAreInputErrors) {
  SimulationOptions o;
  o.t_end = 1;
  o.output_times = {0.5, 1.5};
  EXPECT_THAT([&] { output_times(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr("output time 1.5 is outside [0, 1]")));
  o.output_times.clear();
  o.output_interval = 0;
  EXPECT_THAT([&] { output_times(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr("output interval must be > 0")));
  o.output_interval = 1e-3;
  o.t_end = 0;
  EXPECT_THAT([&] { output_times(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr("t_end must be greater")));
}

TEST(Simulation, DiagramWithoutStatesNeedsNoSolver) {
  Diagram d;
  d.add("Clock", "clk");
  d.add("Fcn", "sq", {{"expr", "u^2"}});
  d.connect("clk", "sq");
  d.log("sq", "y");
  auto model = compile(std::move(d));
  SimulationOptions o;
  o.t_end = 0.5;
  o.output_interval = 0.1;
  SimulationResult r = simulate(*model, o);
  ASSERT_FALSE(r.failure);
  EXPECT_EQ(r.solver, "none (no states)");
  std::vector<double> t = r.column("time"), y = r.column("y");
  ASSERT_EQ(t.size(), 6u);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_DOUBLE_EQ(y[i], t[i] * t[i]);
}

TEST(Simulation, ColumnOfAnAbsentNameNamesIt) {
  auto model = step_into_integrator();
  SimulationOptions o;
  o.t_end = 0.01;
  SimulationResult r = simulate(*model, o);
  EXPECT_EQ(r.columns, (std::vector<std::string>{"time", "u", "x"}));
  EXPECT_THAT([&] { r.column("nope"); }, ::testing::ThrowsMessage<std::out_of_range>(HasSubstr("'nope'")));
}

}  // namespace
}  // namespace blocksim
