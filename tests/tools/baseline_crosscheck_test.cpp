// The shipped diagrams against the hand-coded baseline (tools/bench/baseline_actuator):
// the same equations written twice, once as wired blocks and once as one right-hand
// side, integrated with the same CVODE settings (BDF, rtol 1e-6, atol = rtol *
// nominal per state). The trajectories must agree to well inside what either
// tolerance could explain as a modelling difference: x within 10 um, PA and PB within
// 200 Pa, sample by sample on the common 1 ms grid.
//
// E2 is compared over its first 2 s only: later, the stick-slip of the piston near
// the set point is sensitive to the tolerances (each stick/slip decision is taken
// at slightly different times by the two integrations, and the differences grow).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/studies/runner.h"
#include "tools/bench/baseline_actuator.h"

namespace blocksim {
namespace baseline_crosscheck_test {

using bench::BaselineConfig;
using bench::BaselineMode;
using bench::BaselineResult;

constexpr double kMaxDx = 10e-6;   // [m]
constexpr double kMaxDp = 200.0;   // [Pa]

RunOutcome run(const std::string& diagram, double t_end) {
  RunRequest req;
  req.diagram = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/" + diagram;
  req.simulation.t_end = t_end;
  return run_diagram(req);
}

struct Deviation {
  double value = 0;
  double time = 0;
};

Deviation max_deviation(const std::vector<double>& t, const std::vector<double>& a,
                        const std::vector<double>& b) {
  Deviation d;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > d.value) d = {std::abs(a[i] - b[i]), t[i]};
  return d;
}

void compare(const std::string& diagram, const BaselineConfig& config) {
  const RunOutcome diag = run(diagram, config.t_end);
  ASSERT_FALSE(diag.result.failure) << *diag.result.failure;
  const BaselineResult base = bench::run_baseline(config);

  // Same 1 ms grid, same options as far as the comparison is concerned.
  EXPECT_EQ(diag.options.solver.method, SolverMethod::CvodeBdf);
  EXPECT_DOUBLE_EQ(diag.options.solver.rtol, config.rtol);
  EXPECT_DOUBLE_EQ(diag.options.output_interval, config.output_interval);
  const std::vector<double> t = diag.result.column("time");
  ASSERT_EQ(t.size(), base.t.size());
  for (size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(t[i], base.t[i], 1e-12) << "row " << i;

  const Deviation dx = max_deviation(t, diag.result.column("x"), base.x);
  const Deviation dpa = max_deviation(t, diag.result.column("PA"), base.PA);
  const Deviation dpb = max_deviation(t, diag.result.column("PB"), base.PB);
  EXPECT_LE(dx.value, kMaxDx) << "x differs by " << dx.value << " m at t = " << dx.time;
  EXPECT_LE(dpa.value, kMaxDp) << "PA differs by " << dpa.value << " Pa at t = " << dpa.time;
  EXPECT_LE(dpb.value, kMaxDp) << "PB differs by " << dpb.value << " Pa at t = " << dpb.time;
  // The piston must actually move, or agreement would prove little.
  const std::vector<double> x = diag.result.column("x");
  EXPECT_GT(*std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end()), 0.05);
  ::testing::Test::RecordProperty("max_dx_m", std::to_string(dx.value));
  ::testing::Test::RecordProperty("max_dPA_Pa", std::to_string(dpa.value));
  ::testing::Test::RecordProperty("max_dPB_Pa", std::to_string(dpb.value));
}

TEST(BaselineCrosscheck, OpenLoopStepE1a) {
  compare("open_loop_step.xml", bench::e1a_config());
}

TEST(BaselineCrosscheck, CascadeStepE2First2s) {
  BaselineConfig c = bench::step_config(BaselineMode::kClosedLoopCascade);
  c.t_end = 2.0;
  compare("closed_loop_cascade.xml", c);
}

TEST(BaselineCrosscheck, PidStepE2First2s) {
  BaselineConfig c = bench::step_config(BaselineMode::kClosedLoopPid);
  c.t_end = 2.0;
  compare("closed_loop_pid.xml", c);
}

}  // namespace
}  // namespace blocksim
