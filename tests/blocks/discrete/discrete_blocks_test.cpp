// The discrete blocks alone: one sample hit at a time (outputs from the current
// discrete states, then update), sequences worked out by hand.
#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace discrete_blocks_test {

TEST(UnitDelay, OutputsThePreviousInput) {
  testing::BlockHarness h("UnitDelay", {{"Ts", "0.1"}, {"x0", "7"}});
  EXPECT_EQ(h.block().sample_time().period, 0.1);
  EXPECT_FALSE(h.block().feeds_through(0, 0));
  std::vector<double> out;
  for (double u : {1.0, 2.0, 3.0}) {
    h.set_input("u", u);
    h.sample_hit(0);
    out.push_back(h.output("y"));
  }
  EXPECT_EQ(out, (std::vector{7.0, 1.0, 2.0}));
  EXPECT_EQ(h.discrete_state("x"), 3.0);
}

TEST(UnitDelay, DelaysEveryElement) {
  testing::BlockHarness h("UnitDelay", {{"Ts", "1"}});
  h.set_input("u", std::vector{1.0, -1.0});
  h.sample_hit(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{0.0, 0.0}));
  h.sample_hit(1);
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.0, -1.0}));
}

TEST(ZeroOrderHold, PassesItsInputAtAHitAndSamplesAnyRate) {
  testing::BlockHarness h("ZeroOrderHold", {{"Ts", "0.5"}, {"offset", "0.25"}});
  EXPECT_EQ(h.block().sample_time().offset, 0.25);
  EXPECT_EQ(h.block().input_rates(), InputRates::Any);
  h.set_input("u", 4.0);
  h.sample_hit(0.25);
  EXPECT_EQ(h.output("y"), 4.0);
  testing::BlockHarness rt("RateTransition", {{"Ts", "0.5"}});
  EXPECT_EQ(rt.block().input_rates(), InputRates::Any);
}

TEST(DiscreteBlocks, RejectBadSampleTimes) {
  EXPECT_TRUE(test_support::rejects_param("UnitDelay", {{"Ts", "0"}}, "Ts", "must be in \\[1e-09, 1e\\+09\\]"));
  // Ts = 1e-300 passed Ts > 0 and never ended.
  EXPECT_TRUE(test_support::rejects_param("UnitDelay", {{"Ts", "1e-300"}}, "Ts", "got 1e-300"));
  EXPECT_TRUE(test_support::rejects_param("ZeroOrderHold", {{"Ts", "0.1"}, {"offset", "0.1"}}, "offset",
                                          "below the sample time"));
  EXPECT_TRUE(test_support::rejects_param("DiscreteTransferFunction", {{"Ts", "1"}, {"num", "[1 0 0]"}, {"den", "[1 0]"}},
                                          "num", "not causal"));
  EXPECT_TRUE(test_support::rejects_param("DiscretePID", {{"Ts", "1"}, {"Kp", "1"}, {"Ki", "0"}, {"Kd", "0"},
                                                          {"umin", "1"}, {"umax", "0"}},
                                          "umin", "below 'umax'"));
}

// u = 1, K = 1, Ts = 0.5: forward Euler y = 0, 0.5, 1; backward 0.5, 1, 1.5;
// trapezoidal 0.25, 0.75, 1.25.
TEST(DiscreteIntegrator, ThreeMethodsOnAConstant) {
  for (const auto& [method, want] : std::vector<std::pair<std::string, std::vector<double>>>{
           {"forward-euler", {0, 0.5, 1}}, {"backward-euler", {0.5, 1, 1.5}}, {"trapezoidal", {0.25, 0.75, 1.25}}}) {
    testing::BlockHarness h("DiscreteIntegrator", {{"Ts", "0.5"}, {"method", method}});
    EXPECT_EQ(h.block().feeds_through(0, 0), method != "forward-euler") << method;
    h.set_input("u", 1.0);
    std::vector<double> got;
    for (int k = 0; k < 3; ++k) {
      h.sample_hit(0.5 * k);
      got.push_back(h.output("y"));
    }
    EXPECT_EQ(got, want) << method;
  }
}

// A pure integral controller Ki = 2, Ts = 0.1, e = 1: I[k] = 0.2 k, u = I, no feedthrough.
TEST(DiscretePid, IntegralOnlyHasNoFeedthrough) {
  testing::BlockHarness h("DiscretePID", {{"Kp", "0"}, {"Ki", "2"}, {"Kd", "0"}, {"Ts", "0.1"}});
  EXPECT_FALSE(h.block().feeds_through(0, 0));
  h.set_input("e", 1.0);
  h.initialize(0);
  std::vector<double> got;
  for (int k = 0; k < 3; ++k) {
    h.sample_hit(0.1 * k);
    got.push_back(h.output("u"));
  }
  EXPECT_NEAR(got[0], 0.0, 1e-15);
  EXPECT_NEAR(got[1], 0.2, 1e-15);
  EXPECT_NEAR(got[2], 0.4, 1e-15);
}

// The filter starts at rest on the initial error: a constant error gives D = 0, so u =
// Kp*e + I from the first hit on (no derivative kick).
TEST(DiscretePid, NoDerivativeKickAtTheStart) {
  for (const char* method : {"backward-euler", "tustin"}) {
    testing::BlockHarness h("DiscretePID", {{"Kp", "3"}, {"Ki", "0"}, {"Kd", "2"}, {"Ts", "0.01"},
                                            {"derivative", method}});
    h.set_input("e", 0.5);
    h.initialize(0);
    h.sample_hit(0);
    EXPECT_NEAR(h.output("u"), 1.5, 1e-12) << method;
    h.sample_hit(0.01);
    EXPECT_NEAR(h.output("u"), 1.5, 1e-12) << method;
  }
}

TEST(DiscreteTransferFunction, DirectFormTwoState) {
  // (z + 0.5)/(z^2 - 0.25): y[k] = 0.25 y[k-2] + u[k-1] + 0.5 u[k-2]; u = 1 from k = 0.
  testing::BlockHarness h("DiscreteTransferFunction", {{"Ts", "1"}, {"num", "[1 0.5]"}, {"den", "[1 0 -0.25]"}});
  EXPECT_FALSE(h.block().feeds_through(0, 0));
  h.set_input("u", 1.0);
  std::vector<double> got;
  for (int k = 0; k < 4; ++k) {
    h.sample_hit(k);
    got.push_back(h.output("y"));
  }
  // 0, 1, 0 + 1 + 0.5 = 1.5, 0.25 + 1 + 0.5 = 1.75
  EXPECT_EQ(got, (std::vector{0.0, 1.0, 1.5, 1.75}));
}

}  // namespace
}  // namespace blocksim::blocks
