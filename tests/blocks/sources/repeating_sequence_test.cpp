#include "blocks/sources/repeating_sequence.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace repeating_sequence_test {

double at(testing::BlockHarness& h, double t) {
  h.compute_outputs(t);
  return h.output("y");
}

// A triangle 0 -> 2 -> 0 over 2 s, repeated.
TEST(RepeatingSequence, RepeatsTheInterpolatedWaveform) {
  testing::BlockHarness h("RepeatingSequence", {{"times", "0, 0.5, 2"}, {"values", "0, 2, 0"}});
  for (double k : {0.0, 1.0, 7.0}) {
    EXPECT_DOUBLE_EQ(at(h, 2 * k + 0.25), 1.0) << k;
    EXPECT_NEAR(at(h, 2 * k + 1.25), 1.0, 1e-12) << k;
  }
  // Stops at each kink: t = 0.5 and 2k of every period.
  EXPECT_EQ(h.discontinuities(0, 4.2), (std::vector<double>{0, 0.5, 2, 2.5, 4}));
}

TEST(RepeatingSequence, RejectsTimesThatDoNotStartAtZero) {
  EXPECT_TRUE(test_support::rejects_param("RepeatingSequence", {{"times", "1, 2"}, {"values", "0, 1"}}, "times",
                                          "start at 0"));
  EXPECT_TRUE(test_support::rejects_param("RepeatingSequence", {{"times", "0, 1"}, {"values", "0"}}, "values",
                                          "1 elements for 2 times"));
}

}  // namespace
}  // namespace blocksim::blocks
