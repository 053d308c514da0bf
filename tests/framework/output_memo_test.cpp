// CompiledModel's outputs memo and constant blocks: at the point where every output
// was just computed, compute_outputs does not evaluate the blocks again (CVODE's
// surfaces at an output time, then the recorded row), but anything else that
// outputs depend on makes it evaluate; a Constant is evaluated once, at compile time.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "framework/block.h"
#include "framework/model/compiled_model.h"
#include "framework/model/diagram.h"
#include "tests/framework/counting_block.h"

namespace blocksim {
namespace output_memo_test {

using testing::Counting;

// c = 3 (Constant) -> x (Integrator, x0 = 1) -> k (Counting); k's output logged.
std::unique_ptr<CompiledModel> model(int* calls) {
  Diagram d("memo");
  d.add("Constant", "c", {{"value", "3"}});
  d.add("Integrator", "x", {{"x0", "1"}});
  d.add_block("k", "Counting", std::make_unique<Counting>(calls));
  d.connect("c", "x");
  d.connect("x", "k");
  d.log("k", "y");
  return compile(std::move(d));
}

TEST(OutputsMemo, TheSamePointIsNotEvaluatedTwice) {
  int calls = 0;
  auto m = model(&calls);
  std::vector<double> x{1.0}, dx(1);
  ASSERT_TRUE(m->compute_outputs(0.5, x.data()));
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(m->compute_outputs(0.5, x.data()));
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(m->compute_derivatives(0.5, x.data(), dx.data()));  // outputs, then dx
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(dx[0], 3.0);
  double row = 0;
  m->read_logs(&row);
  EXPECT_EQ(row, 2.0);
  // Another state or another time: evaluated.
  x[0] = 1.5;
  ASSERT_TRUE(m->compute_outputs(0.5, x.data()));
  EXPECT_EQ(calls, 2);
  m->read_logs(&row);
  EXPECT_EQ(row, 3.0);
  ASSERT_TRUE(m->compute_outputs(0.6, x.data()));
  EXPECT_EQ(calls, 3);
}

TEST(OutputsMemo, ModesHitsCrossingsAndRestartsEvaluateAgain) {
  int calls = 0;
  auto m = model(&calls);
  std::vector<double> x = m->initial_states(0.0);
  const int after_init = calls;
  auto again = [&](const char* what) {
    const int before = calls;
    ASSERT_TRUE(m->compute_outputs(0.25, x.data()));
    ASSERT_TRUE(m->compute_outputs(0.25, x.data()));
    EXPECT_EQ(calls, before + 1) << what;
  };
  again("after initial_states");
  EXPECT_GT(calls, after_init);
  m->clear_hits();
  again("clear_hits");
  m->clear_crossings();
  again("clear_crossings");
  m->set_zero_crossing_detection(true);
  again("set_zero_crossing_detection");
  m->update_discrete(0.25, x.data());
  again("update_discrete");
  m->initial_states(0.0);
  again("initial_states");
}

TEST(ConstantBlocks, AreEvaluatedOnceWhenCompiled) {
  int calls = 0;
  auto m = model(&calls);
  // Before any evaluation the constant's output is already there.
  EXPECT_EQ(*m->signal({0, 0}), 3.0);
  std::vector<double> x{1.0}, dx(1);
  ASSERT_TRUE(m->compute_derivatives(0.0, x.data(), dx.data()));
  EXPECT_EQ(dx[0], 3.0);
}

}  // namespace
}  // namespace blocksim
