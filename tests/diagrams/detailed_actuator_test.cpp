// diagrams/variants/detailed_actuator: the actuator with spool dynamics, a valve flow
// characteristic from CSV, lines, seal leakage and sampled sensors runs the open-loop
// step of E1a and keeps the invariants of its parts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "framework/io/parameter_file.h"
#include "framework/studies/metrics.h"
#include "framework/studies/runner.h"
#include "tests/scratch_dir.h"

namespace blocksim {
namespace detailed_actuator_test {

namespace fs = std::filesystem;

double at(const SimulationResult& r, const std::string& column, double t) {
  const std::vector<double> time = r.column("time"), v = r.column(column);
  for (size_t i = 0; i < time.size(); ++i)
    if (std::abs(time[i] - t) < 1e-9) return v[i];
  throw std::out_of_range("no sample at t");
}

TEST(DetailedActuator, OpenLoopStepRunsIntoBothStopsWithSensorsWithinTheirNoise) {
  const testing::ScratchDir dir("blocksim_detailed_actuator");
  std::ofstream(dir / "e1a.xml") << R"(<diagram name="e1a_detailed">
  <include file=")" << BLOCKSIM_SOURCE_DIR << R"(/diagrams/variants/detailed_actuator/lib/pneumatic_actuator.xml"/>
  <block type="Step" name="up" time="0.1" final="2"/>
  <block type="Step" name="down" time="2" final="-4"/>
  <block type="Sum" name="u" signs="++"/>
  <subsystem type="PneumaticActuator" name="plant"/>
  <connect from="up" to="u.in1"/>
  <connect from="down" to="u.in2"/>
  <connect from="u" to="plant.u"/>
  <log signal="plant.x" as="x"/>
  <log signal="plant.x_true" as="x_true"/>
  <log signal="plant.PA" as="PA"/>
  <log signal="plant.PB" as="PB"/>
  <log signal="plant.leak" as="leak"/>
  <log signal="plant.X" as="X"/>
  <simulation t_end="4" output_interval="1e-3"/>
</diagram>)";
  RunRequest request;
  request.diagram = (dir / "e1a.xml").string();
  RunOutcome o = run_diagram(request);
  ASSERT_FALSE(o.result.failure) << *o.result.failure;
  const SimulationResult& r = o.result;
  // Extends into the far stop under +2 V, then retracts under -2 V.
  EXPECT_GT(at(r, "x_true", 1.9), 0.49);
  EXPECT_LT(at(r, "x_true", 3.9), at(r, "x_true", 2.0) - 0.1);
  // The spool settles at Cv u: 3.158e-4 m/V * 2 V.
  EXPECT_NEAR(at(r, "X", 1.5), 3.158e-4 * 2, 1e-9);
  // Position sensor: sigma 10 um, q = 0.5/2^16 m; every reading within 5 sigma + q.
  const std::vector<double> x = r.column("x"), xt = r.column("x_true");
  for (size_t i = 0; i < x.size(); ++i) ASSERT_LT(std::abs(x[i] - xt[i]), 5 * 10e-6 + 0.5 / 65536) << i;
  // The seal leaks from the higher pressure to the lower (pressure noise 500 Pa).
  const std::vector<double> pa = r.column("PA"), pb = r.column("PB"), leak = r.column("leak");
  int checked = 0;
  for (size_t i = 0; i < pa.size(); ++i)
    if (std::abs(pa[i] - pb[i]) > 1e4) {
      EXPECT_EQ(leak[i] > 0, pa[i] > pb[i]) << i;
      ++checked;
    }
  EXPECT_GT(checked, 1000);
}

// Table 2 (E2, step to 0.35 m) with the tuned gains on the detailed actuator: every
// run completes, rises through 90 % of the step and ends within a few centimetres of
// the target (the gains were tuned for the ideal actuator; docs/paper.md gives the
// rows, printed here, and how they compare).
TEST(DetailedActuator, TunedStepResponsesSettleOnTheTarget) {
  const std::string dir = BLOCKSIM_SOURCE_DIR "/diagrams/variants/detailed_actuator/";
  std::printf("  ML [kg]  controller  rise time [s]  settling time [s]  overshoot [%%]  ess [mm]\n");
  for (const char* controller : {"cascade", "pid"})
    for (const char* ml : {"2.5", "5", "8"}) {
      RunRequest request;
      request.diagram = dir + "closed_loop_" + controller + ".xml";
      request.load.overrides = read_parameter_file(dir + "tuned_gains_" + controller + ".xml").overrides();
      request.load.overrides.emplace_back("ML", ml);
      RunOutcome o = run_diagram(request);
      ASSERT_FALSE(o.result.failure) << controller << " ML " << ml << ": " << *o.result.failure;
      const std::vector<double> t = o.result.column("time"), x = o.result.column("x");
      const metrics::StepMetrics m = metrics::step_metrics(t, x, 0.35, x.front(), 1.0);
      std::printf("  %-7s  %-10s  %13.3f  %17s  %13.2f  %8.3f\n", ml, controller, m.rise_time.value_or(NAN),
                  m.settling_time ? std::to_string(*m.settling_time).substr(0, 6).c_str() : "not settled",
                  m.overshoot_percent, 1e3 * m.steady_state_error);
      ASSERT_TRUE(m.rise_time.has_value()) << controller << " ML " << ml;
      EXPECT_LT(m.overshoot_percent, 100.0) << controller << " ML " << ml;
      EXPECT_LT(m.steady_state_error, 0.06) << controller << " ML " << ml;
    }
}

}  // namespace
}  // namespace blocksim
