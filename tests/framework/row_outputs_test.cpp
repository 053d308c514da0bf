// A row computes only the outputs it reads (HybridLayout::row_order): the logged
// signals, what the surfaces and modes read, and every block upstream of them
// through direct feedthrough; the other blocks keep their values until the next
// right-hand side. The logged values are those every output would give.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "framework/block.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "framework/simulation/simulation.h"
#include "tests/framework/counting_block.h"

namespace blocksim {
namespace row_outputs_test {

using testing::Counting;

// x (Integrator of 1, so x = t) -> up (Counting) -> logged (Counting), logged;
//                               -> beside (Counting) -> other (Integrator), not logged.
std::unique_ptr<CompiledModel> model(int* up, int* logged, int* beside) {
  Diagram d("rows");
  d.add("Constant", "one", {{"value", "1"}});
  d.add("Integrator", "x", {{"x0", "0"}});
  d.add_block("up", "Counting", std::make_unique<Counting>(up));
  d.add_block("logged", "Counting", std::make_unique<Counting>(logged));
  d.add_block("beside", "Counting", std::make_unique<Counting>(beside));
  d.add("Integrator", "other", {{"x0", "0"}});
  d.connect("one", "x");
  d.connect("x", "up");
  d.connect("up", "logged");
  d.connect("x", "beside");
  d.connect("beside", "other");
  d.log("logged", "y");
  return compile(std::move(d));
}

TEST(RowOutputs, ARowComputesTheConeOfTheLoggedSignalsOnly) {
  int up = 0, logged = 0, beside = 0;
  auto m = model(&up, &logged, &beside);
  std::vector<double> x = m->initial_states(0.0);
  x[0] = 0.25;
  up = logged = beside = 0;
  ASSERT_TRUE(m->compute_row_outputs(0.25, x.data()));
  EXPECT_EQ(up, 1);
  EXPECT_EQ(logged, 1);
  EXPECT_EQ(beside, 0);
  double row = 0;
  m->read_logs(&row);
  EXPECT_EQ(row, 4 * 0.25);  // y = 2 * (2 * x)
  // The same point again: nothing is evaluated.
  ASSERT_TRUE(m->compute_row_outputs(0.25, x.data()));
  EXPECT_EQ(up + logged + beside, 2);
}

TEST(RowOutputs, EveryOutputComputedAtThePointServesTheRow) {
  int up = 0, logged = 0, beside = 0;
  auto m = model(&up, &logged, &beside);
  std::vector<double> x = m->initial_states(0.0), dx(2);
  x[0] = 0.5;
  up = logged = beside = 0;
  ASSERT_TRUE(m->compute_derivatives(0.5, x.data(), dx.data()));
  ASSERT_TRUE(m->compute_row_outputs(0.5, x.data()));
  EXPECT_EQ(up + logged + beside, 3);
  double row = 0;
  m->read_logs(&row);
  EXPECT_EQ(row, 2.0);
  // A new point: only the row's cone again.
  x[0] = 0.75;
  ASSERT_TRUE(m->compute_row_outputs(0.75, x.data()));
  EXPECT_EQ(beside, 1);
  EXPECT_EQ(up, 2);
}

// In a simulation `beside` runs for the right-hand sides only, `logged` for them and
// the rows, and the rows hold 4 t exactly.
TEST(RowOutputs, ASimulationsRowsEvaluateOnlyTheirCone) {
  int up = 0, logged = 0, beside = 0;
  auto m = model(&up, &logged, &beside);
  SimulationOptions o;
  o.t_end = 1.0;
  o.output_interval = 0.1;
  SimulationResult r = simulate(*m, o);
  ASSERT_FALSE(r.failure) << *r.failure;
  const std::vector<double> y = r.column("y"), t = r.column("time");
  ASSERT_EQ(y.size(), 11u);
  for (size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], 4 * t[k], 1e-12) << t[k];
  EXPECT_EQ(up, logged);
  // The rows at 0.1 ... 0.9 evaluate the cone alone; those at t0 and t_end follow an
  // instant, which computes every output, and reuse it.
  EXPECT_GE(logged - beside, 9);
}

}  // namespace
}  // namespace blocksim
