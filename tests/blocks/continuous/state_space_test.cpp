#include "blocks/continuous/state_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/testing/block_harness.h"
#include "tests/blocks/simulate_diagram.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace state_space_test {

TEST(StateSpace, EvaluatesTheMatricesAndTheirPartials) {
  testing::BlockHarness h("StateSpace", {{"A", "[0 1; -2 -3]"}, {"B", "[0; 1]"}, {"C", "[1 0; 0 1; 1 1]"},
                                         {"D", "[0; 0; 0.5]"}, {"x0", "1, -1"}});
  h.set_input("u", 4.0);
  h.initialize(0);
  EXPECT_EQ(h.states(), (std::vector{1.0, -1.0}));
  const std::vector<double> dx = h.derivatives(0);
  EXPECT_EQ(dx, (std::vector{-1.0, -2.0 + 3.0 + 4.0}));
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.0, -1.0, 2.0}));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  testing::BlockHarness strictly("StateSpace", {{"A", "-1"}, {"B", "1"}, {"C", "1"}, {"D", "0"}});
  EXPECT_FALSE(strictly.block().feeds_through(0, 0));
}

// x'' + 3x' + 2x = u with u = 1, x(0) = x'(0) = 0: x = 1/2 - e^-t + e^-2t / 2.
TEST(StateSpace, StepResponseOfASecondOrderSystemIsAnalytic) {
  Diagram d("ss");
  d.add("Constant", "u", {{"value", "1"}});
  d.add("StateSpace", "plant", {{"A", "[0 1; -2 -3]"}, {"B", "[0; 1]"}, {"C", "[1 0]"}, {"D", "0"}});
  d.connect("u", "plant.u");
  d.log("plant", "x");
  SimulationResult r = test_support::simulate_diagram(std::move(d), 5, 0.1);
  ASSERT_FALSE(r.failure);
  const std::vector<double> t = r.column("time"), x = r.column("x");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(x[i], 0.5 - std::exp(-t[i]) + 0.5 * std::exp(-2 * t[i]), 1e-7) << t[i];
}

TEST(StateSpace, RejectsMatricesOfTheWrongShape) {
  EXPECT_TRUE(test_support::rejects_param("StateSpace", {{"A", "1, 2, 3"}}, "A", "square"));
  EXPECT_TRUE(test_support::rejects_param("StateSpace", {{"A", "[1 0; 0 1]"}, {"B", "1, 2, 3"}}, "B", "n x m"));
  EXPECT_TRUE(test_support::rejects_param("StateSpace", {{"A", "[1 0; 0 1]"}, {"B", "1, 2"}, {"C", "1, 2"}, {"D", "1, 2"}},
                                          "D", "1 x 1"));
  EXPECT_TRUE(test_support::rejects_param("StateSpace", {{"A", "[1 0; 0 1]"}, {"B", "1, 2"}, {"C", "1, 2"}, {"x0", "1, 2, 3"}},
                                          "x0", "3 values for 2 states"));
}

}  // namespace
}  // namespace blocksim::blocks
