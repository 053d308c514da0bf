#include "blocks/discontinuities/rate_limiter.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace rate_limiter_test {

testing::BlockHarness make() {
  return testing::BlockHarness("RateLimiter",
                               {{"rising", "2"}, {"falling", "-3"}, {"tau", "0.01"}});
}

TEST(RateLimiter, SlopeIsLimitedBothWays) {
  auto h = make();
  h.set_state("y", 0.0);
  h.set_input("u", 1.0);  // (1 - 0)/0.01 = 100, limited to 2
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], 2.0);
  h.set_input("u", -1.0);  // -100, limited to -3
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], -3.0);
  h.set_input("u", 0.005);  // 0.5: within the limits, the lag acts
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], 0.5);
}

TEST(RateLimiter, OutputIsTheStateWithoutFeedthrough) {
  auto h = make();
  h.set_state("y", 0.7);
  h.set_input("u", 100.0);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), 0.7);
  EXPECT_FALSE(h.block().feeds_through(0, 0));
}

TEST(RateLimiter, StartsOnItsInput) {
  auto h = make();
  h.set_input("u", -4.0);
  h.initialize(0.0);
  EXPECT_EQ(h.state("y"), -4.0);
  EXPECT_EQ(h.derivatives(0)[0], 0.0);
}

TEST(RateLimiter, InfiniteRisingIsUnlimited) {
  testing::BlockHarness h("RateLimiter", {{"rising", "inf"}, {"tau", "0.01"}});
  h.set_input("u", 1.0);
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], 100.0);
}

TEST(RateLimiter, RejectsWrongSignedRatesAndTau) {
  EXPECT_TRUE(test_support::rejects_param("RateLimiter", {{"falling", "1"}}, "falling", "<= 0"));
  EXPECT_TRUE(test_support::rejects_param("RateLimiter", {{"rising", "-1"}}, "rising", ">= 0"));
  EXPECT_TRUE(test_support::rejects_param("RateLimiter", {{"tau", "0"}}, "tau", "> 0"));
}

}  // namespace
}  // namespace blocksim::blocks
