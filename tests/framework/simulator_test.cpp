// The Simulator (framework/simulation/simulator.h) and the layout/workspace split
// (framework/model/model_layout.h, workspace.h): advancing in pieces reaches the
// analytic solution, a run leaves the workspace as new (a second run gives the same
// numbers with no reset by hand), and models sharing one layout run as their own
// compiles do, from several threads at once.
#include "framework/simulation/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <span>
#include <thread>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace simulator_test {

// Constant c -> Integrator x (x0): x(t) = x0 + c t. A Saturation of a sine adds
// modes and surfaces; a UnitDelay of a sampled clock adds a discrete rate.
Diagram ramp(const std::string& c, const std::string& x0) {
  Diagram d("ramp");
  d.add("Constant", "c", {{"value", c}});
  d.add("Integrator", "x", {{"x0", x0}});
  d.add("Sine", "s", {{"amplitude", "2"}, {"frequency", "1"}});
  d.add("Saturation", "sat", {{"lower", "-1"}, {"upper", "1"}});
  d.add("Clock", "t");
  d.add("UnitDelay", "delay", {{"Ts", "0.1"}});
  d.add("ZeroOrderHold", "sampled", {{"Ts", "0.1"}});  // the explicit rate transition
  d.connect("c", "x");
  d.connect("s.y", "sat");
  d.connect("t", "sampled");
  d.connect("sampled", "delay");
  d.log("x", "x");
  d.log("sat", "sat");
  d.log("delay", "delay");
  return d;
}

SimulationOptions options() {
  SimulationOptions o;
  o.t_end = 2;
  o.output_interval = 0.05;
  return o;
}

TEST(Simulator, AdvancesInPiecesToTheAnalyticSolution) {
  auto m = compile(ramp("2", "1"));
  const SimulationOptions o = options();
  Simulator sim(*m, o);
  sim.initialize();
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.state()[0], 1.0);
  sim.advance_to(0.5);
  EXPECT_EQ(sim.time(), 0.5);
  EXPECT_NEAR(sim.state()[0], 2.0, 1e-6);
  sim.advance_to(1.25);
  EXPECT_NEAR(sim.state()[0], 3.5, 1e-6);
  // The delay's output at 1.25 is the clock at the hit before the last one, 1.1.
  ASSERT_TRUE(m->compute_outputs(sim.time(), sim.state().data()));
  EXPECT_NEAR(*m->signal({5, 0}), 1.1, 1e-12);
}

TEST(Simulator, ARunLeavesTheWorkspaceAsNew) {
  auto m = compile(ramp("2", "1"));
  const SimulationResult first = simulate(*m, options());
  ASSERT_FALSE(first.failure);
  EXPECT_GT(first.events.size(), 0u);  // the saturation's corners
  EXPECT_FALSE(m->workspace().detection());
  for (signed char c : m->workspace().crossed()) EXPECT_EQ(c, 0);
  const SimulationResult second = simulate(*m, options());
  EXPECT_TRUE(first.values == second.values);  // bit for bit
  EXPECT_EQ(first.events.size(), second.events.size());
  EXPECT_EQ(first.stats.steps, second.stats.steps);
}

TEST(ModelLayout, ModelsOnOneLayoutRunAsTheirOwnCompiles) {
  auto a = compile(ramp("2", "1"));
  auto b = compile(ramp("-3", "4"), a->layout());  // other values, same structure
  EXPECT_EQ(a->layout().get(), b->layout().get());
  auto fresh = compile(ramp("-3", "4"));
  const SimulationResult want = simulate(*fresh, options());
  EXPECT_NEAR(want.column("x").back(), 4.0 - 3.0 * 2.0, 1e-6);
  // Both models on the shared layout at once, on two threads.
  SimulationResult got_a, got_b;
  std::thread ta([&] { got_a = simulate(*a, options()); });
  std::thread tb([&] { got_b = simulate(*b, options()); });
  ta.join();
  tb.join();
  EXPECT_TRUE(got_b.values == want.values);
  EXPECT_EQ(got_b.stats.steps, want.stats.steps);
  EXPECT_NEAR(got_a.column("x").back(), 1.0 + 2.0 * 2.0, 1e-6);
}

TEST(ModelLayout, SameStructureIgnoresValuesButNotSampleTimes) {
  Diagram d("blocks");
  d.add("Integrator", "x1", {{"x0", "1"}});
  d.add("Integrator", "x2", {{"x0", "2"}});
  d.add("UnitDelay", "d1", {{"Ts", "0.1"}});
  d.add("UnitDelay", "d2", {{"Ts", "0.2"}});
  const auto& b = d.blocks();
  EXPECT_TRUE(same_structure(*b[0].block, *b[1].block));
  EXPECT_FALSE(same_structure(*b[2].block, *b[3].block));
  EXPECT_FALSE(same_structure(*b[0].block, *b[2].block));
}


// The row observer sees each row as it is recorded, the same values the result
// keeps; returning false stops the run there (blocksim serve streams and stops so).
TEST(Simulator, HandsEachRowToItsObserverAndStopsWhenItSaysSo) {
  auto m = compile(ramp("2", "1"));
  const SimulationOptions o = options();
  std::vector<double> seen;
  Simulator all(*m, o);
  all.observe_rows([&](std::span<const double> row) {
    seen.insert(seen.end(), row.begin(), row.end());
    return true;
  });
  const SimulationResult full = all.run();
  EXPECT_FALSE(all.stopped());
  ASSERT_EQ(full.rows(), 41u);  // 0, 0.05, ..., 2
  EXPECT_EQ(seen, full.values);

  int rows = 0;
  Simulator five(*m, o);
  five.observe_rows([&](std::span<const double> row) {
    EXPECT_NEAR(row[1], 1 + 2 * row[0], 1e-6);  // x = x0 + c t as it streams
    return ++rows < 5;
  });
  const SimulationResult stopped = five.run();
  EXPECT_TRUE(five.stopped());
  EXPECT_FALSE(stopped.failure);
  ASSERT_EQ(stopped.rows(), 5u);
  EXPECT_DOUBLE_EQ(stopped.values[4 * stopped.columns.size()], 0.2);
}

}  // namespace
}  // namespace blocksim
