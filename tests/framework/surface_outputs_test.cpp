// The zero-crossing surfaces compute only the outputs they read: a block upstream of
// a Saturation's input is evaluated for them, one downstream of it or beside it is
// not, except where every output was just computed anyway (at an output time they
// compute the row's outputs, tests/framework/row_outputs_test.cpp). The surfaces' values are the same
// either way.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "framework/block.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "tests/framework/counting_block.h"
#include "framework/simulation/simulation.h"

namespace blocksim {
namespace surface_outputs_test {

using testing::Counting;

// x (Integrator of 1, so x = t) -> up (Counting) -> sat [-1, 1] -> area (Integrator)
//                               -> beside (Counting) -> other (Integrator)
// and sat -> after (Counting) -> terminal (Integrator).
std::unique_ptr<CompiledModel> model(int* up, int* beside, int* after) {
  Diagram d("surfaces");
  d.add("Constant", "one", {{"value", "1"}});
  d.add("Integrator", "x", {{"x0", "0"}});
  d.add_block("up", "Counting", std::make_unique<Counting>(up));
  d.add_block("beside", "Counting", std::make_unique<Counting>(beside));
  d.add_block("after", "Counting", std::make_unique<Counting>(after));
  d.add("Saturation", "sat", {{"lower", "-1"}, {"upper", "1"}});
  for (const char* i : {"area", "other", "terminal"}) d.add("Integrator", i, {{"x0", "0"}});
  d.connect("one", "x");
  d.connect("x", "up");
  d.connect("x", "beside");
  d.connect("up", "sat");
  d.connect("sat", "area");
  d.connect("sat", "after");
  d.connect("beside", "other");
  d.connect("after", "terminal");
  d.log("area", "area");
  return compile(std::move(d));
}

TEST(SurfaceOutputs, SurfacesEvaluateOnlyWhatTheyRead) {
  int up = 0, beside = 0, after = 0;
  auto m = model(&up, &beside, &after);
  std::vector<double> x = m->initial_states(0.0);
  m->set_zero_crossing_detection(true);
  ASSERT_EQ(m->num_zero_crossings(), 2);
  x[0] = 0.3;  // u = 0.6 at sat
  std::vector<double> g(2), g_full(2);
  up = beside = after = 0;
  ASSERT_TRUE(m->compute_zero_crossings(0.3, x.data(), g.data()));
  EXPECT_EQ(up, 1);
  EXPECT_EQ(beside, 0);
  EXPECT_EQ(after, 0);
  // The same surfaces from every output: the memo holds the point, so nothing more.
  ASSERT_TRUE(m->compute_outputs(0.3, x.data()));
  EXPECT_EQ(up, 2);
  EXPECT_EQ(beside, 1);
  EXPECT_EQ(after, 1);
  ASSERT_TRUE(m->compute_zero_crossings(0.3, x.data(), g_full.data()));
  EXPECT_EQ(up, 2);
  EXPECT_EQ(g, g_full);
  // Whatever the surfaces' sign convention, they are u - 1 and u + 1 up to sign.
  EXPECT_NEAR(std::abs(g[0]) + std::abs(g[1]), 0.4 + 1.6, 1e-15);
}

// At an output time the surfaces compute the row's outputs (the logged `area`, an
// Integrator, and what the surfaces read), which the row then reuses; `beside` and
// `after` reach neither and wait for the next right-hand side.
TEST(SurfaceOutputs, AtAnOutputTimeTheRowsOutputsAreComputedOnceForTheSurfacesAndTheRow) {
  int up = 0, beside = 0, after = 0;
  auto m = model(&up, &beside, &after);
  std::vector<double> x = m->initial_states(0.0);
  m->set_zero_crossing_detection(true);
  x[0] = 0.5;
  std::vector<double> g(2);
  up = beside = after = 0;
  m->expect_output_at(0.5);
  ASSERT_TRUE(m->compute_zero_crossings(0.5, x.data(), g.data()));
  ASSERT_TRUE(m->compute_row_outputs(0.5, x.data()));
  EXPECT_EQ(up, 1);
  EXPECT_EQ(beside, 0);
  EXPECT_EQ(after, 0);
  // Every output, asked for, is computed: the row's memo is not the full one.
  ASSERT_TRUE(m->compute_outputs(0.5, x.data()));
  EXPECT_EQ(up, 2);
  EXPECT_EQ(beside, 1);
  EXPECT_EQ(after, 1);
}

// In a simulation the downstream blocks are evaluated less often than the upstream
// one, by at most the surface evaluations and the rows (whose cone holds the
// surfaces' inputs, not `beside` or `after`), and the integral of the clipped ramp is
// exact: the limit at t = 0.5 is located, area = t^2 before it, t - 0.25 after.
TEST(SurfaceOutputs, ASimulationEvaluatesTheRestOnlyForDerivativesAndRows) {
  int up = 0, beside = 0, after = 0;
  auto m = model(&up, &beside, &after);
  SimulationOptions o;
  o.t_end = 1.0;
  o.output_interval = 0.1;
  o.solver.rtol = 1e-8;
  SimulationResult r = simulate(*m, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_GT(up, beside);
  EXPECT_EQ(beside, after);
  EXPECT_LE(up - beside, r.stats.root_evals + static_cast<long>(r.column("time").size()));
  EXPECT_NEAR(r.column("area").back(), 0.75, 1e-6);
}

}  // namespace
}  // namespace blocksim
