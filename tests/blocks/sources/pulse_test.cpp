#include "blocks/sources/pulse.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace pulse_test {

double at(testing::BlockHarness& h, double t) {
  h.compute_outputs(t);
  return h.output("y");
}

TEST(Pulse, IsHighForTheDutyFractionOfEachPeriodAfterTheDelay) {
  testing::BlockHarness h("Pulse", {{"amplitude", "3"}, {"period", "0.4"}, {"duty", "0.25"}, {"delay", "1"}});
  EXPECT_EQ(at(h, 0.99), 0.0);
  EXPECT_EQ(at(h, 1.0), 3.0);
  EXPECT_EQ(at(h, 1.09), 3.0);
  EXPECT_EQ(at(h, 1.1), 0.0);   // the falling edge belongs to the low part
  EXPECT_EQ(at(h, 1.0 + 10 * 0.4), 3.0);  // an edge computed as the solver stops there
  EXPECT_EQ(at(h, 1.0 + 10 * 0.4 + 0.25 * 0.4), 0.0);
  const std::vector<double> edges = h.discontinuities(0, 1.85);
  const std::vector<double> want{1.0, 1.1, 1.4, 1.5, 1.8};
  ASSERT_EQ(edges.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(edges[i], want[i], 1e-15);
}

TEST(Pulse, RejectsADutyOutsideTheOpenInterval) {
  EXPECT_TRUE(test_support::rejects_param("Pulse", {{"duty", "1"}}, "duty", "in \\(0, 1\\)"));
  EXPECT_TRUE(test_support::rejects_param("Pulse", {{"period", "0"}}, "period", "positive|> 0"));
}

}  // namespace
}  // namespace blocksim::blocks
