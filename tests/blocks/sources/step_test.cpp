#include "blocks/sources/step.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace step_test {

TEST(Step, JumpsAtItsTime) {
  testing::BlockHarness h("Step", {{"time", "0.5"}, {"initial", "2"}, {"final", "-1"}});
  h.compute_outputs(0.49);
  EXPECT_EQ(h.output("y"), 2.0);
  h.compute_outputs(0.5);  // the step time belongs to the new value
  EXPECT_EQ(h.output("y"), -1.0);
  h.compute_outputs(3.0);
  EXPECT_EQ(h.output("y"), -1.0);
}

TEST(Step, DefaultsGoFromZeroToOneAtZero) {
  testing::BlockHarness h("Step");
  h.compute_outputs(-1e-9);
  EXPECT_EQ(h.output("y"), 0.0);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), 1.0);
}

TEST(Step, ReportsItsEdgeOnlyInsideTheInterval) {
  testing::BlockHarness h("Step", {{"time", "0.1"}});
  EXPECT_EQ(h.discontinuities(0.0, 4.0), std::vector{0.1});
  EXPECT_TRUE(h.discontinuities(0.2, 4.0).empty());
  EXPECT_TRUE(h.discontinuities(0.0, 0.05).empty());
}

TEST(Step, RejectsNonFiniteTime) {
  EXPECT_TRUE(test_support::rejects_param("Step", {{"time", "inf"}}, "time", "not finite"));
}

}  // namespace
}  // namespace blocksim::blocks
