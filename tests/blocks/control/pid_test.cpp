#include "blocks/control/pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace pid_test {

// Kp = 2, Ki = 3, Kd = 0.5, N = 10, Kb = 1, limits [-1, 4].
testing::BlockHarness make(const std::string& anti_windup) {
  return testing::BlockHarness("PID", {{"Kp", "2"},
                                       {"Ki", "3"},
                                       {"Kd", "0.5"},
                                       {"N", "10"},
                                       {"Kb", "1"},
                                       {"umin", "-1"},
                                       {"umax", "4"},
                                       {"anti_windup", anti_windup}});
}

struct Case {
  double I, F, e;
};

// Sets the states and input, evaluates, and returns dI/dt.
double run(testing::BlockHarness& h, Case c) {
  h.set_state("I", c.I);
  h.set_state("F", c.F);
  h.set_input("e", c.e);
  h.derivatives(0.0);
  return h.derivative("I");
}

TEST(Pid, UnsaturatedIsTheSameInEveryMode) {
  for (const char* mode : {"back-calculation", "clamping", "none"}) {
    SCOPED_TRACE(mode);
    auto h = make(mode);
    // D = 10*(0.5*0.4 - 0.1) = 1; u_pre = 2*0.4 + 0.2 + 1 = 2.
    double di = run(h, {0.2, 0.1, 0.4});
    EXPECT_DOUBLE_EQ(h.output("u_unsat"), 2.0);
    EXPECT_DOUBLE_EQ(h.output("u"), 2.0);
    EXPECT_DOUBLE_EQ(di, 1.2);  // Ki*e
    EXPECT_DOUBLE_EQ(h.derivative("F"), 1.0);
  }
}

TEST(Pid, SaturatedHighPushingOut) {
  // D = 10*(0.5*2 - 0.1) = 9; u_pre = 4 + 0.2 + 9 = 13.2; u = 4; Ki*e = 6.
  const Case c{0.2, 0.1, 2.0};
  auto back = make("back-calculation");
  EXPECT_DOUBLE_EQ(run(back, c), 6.0 + (4.0 - 13.2));
  EXPECT_DOUBLE_EQ(back.output("u_unsat"), 13.2);
  EXPECT_DOUBLE_EQ(back.output("u"), 4.0);
  EXPECT_DOUBLE_EQ(back.derivative("F"), 9.0);
  auto clamp = make("clamping");
  EXPECT_EQ(run(clamp, c), 0.0);
  auto none = make("none");
  EXPECT_DOUBLE_EQ(run(none, c), 6.0);
}

TEST(Pid, SaturatedHighButErrorPullsBack) {
  // D = 10*(0.5*(-0.1) - 0) = -0.5; u_pre = -0.2 + 10 - 0.5 = 9.3 > 4; Ki*e = -0.3.
  const Case c{10.0, 0.0, -0.1};
  auto clamp = make("clamping");
  EXPECT_DOUBLE_EQ(run(clamp, c), -0.3);  // integrating brings u back: allowed
  EXPECT_DOUBLE_EQ(clamp.output("u"), 4.0);
  auto back = make("back-calculation");
  EXPECT_DOUBLE_EQ(run(back, c), -0.3 + (4.0 - 9.3));
}

TEST(Pid, SaturatedLow) {
  // D = 10*(0.5*(-0.5)) = -2.5; u_pre = -1 - 3 - 2.5 = -6.5; u = -1; Ki*e = -1.5.
  const Case c{-3.0, 0.0, -0.5};
  auto back = make("back-calculation");
  EXPECT_DOUBLE_EQ(run(back, c), -1.5 + (-1.0 + 6.5));
  EXPECT_DOUBLE_EQ(back.output("u_unsat"), -6.5);
  EXPECT_DOUBLE_EQ(back.output("u"), -1.0);
  auto clamp = make("clamping");
  EXPECT_EQ(run(clamp, c), 0.0);
  auto none = make("none");
  EXPECT_DOUBLE_EQ(run(none, c), -1.5);
}

TEST(Pid, NoDerivativeKickAfterInitialize) {
  // Table 1 gains on the 0.1 m step of E2.
  testing::BlockHarness h(
      "PID", {{"Kp", "126.82"}, {"Ki", "99.24"}, {"Kd", "16.98"}, {"umin", "-10"}, {"umax", "10"}});
  h.set_state("I", 5.0);  // initialize must reset it
  h.set_input("e", 0.1);
  h.initialize(0.0);
  EXPECT_EQ(h.state("I"), 0.0);
  EXPECT_DOUBLE_EQ(h.state("F"), 1.698);
  h.derivatives(0.0);
  EXPECT_NEAR(h.output("u_unsat"), 12.682, 1e-12);  // Kp*e only: D(0) = 0
  EXPECT_EQ(h.output("u"), 10.0);
  EXPECT_NEAR(h.derivative("F"), 0.0, 1e-12);
  // Back-calculation with the default Kb = 1: 99.24*0.1 + (10 - 12.682).
  EXPECT_NEAR(h.derivative("I"), 9.924 - 2.682, 1e-12);
}

TEST(Pid, DefaultsHaveNoLimits) {
  testing::BlockHarness h("PID", {{"Kp", "1"}, {"Ki", "0"}, {"Kd", "0"}});
  h.set_input("e", 1e6);
  h.derivatives(0.0);
  EXPECT_EQ(h.output("u"), 1e6);
  EXPECT_EQ(h.derivative("I"), 0.0);
}

TEST(Pid, FeedthroughOnlyWithProportionalOrDerivativeAction) {
  testing::BlockHarness pd("PID", {{"Kp", "0"}, {"Ki", "1"}, {"Kd", "0.1"}});
  EXPECT_TRUE(pd.block().feeds_through(pd.block().find_output("u"), 0));
  EXPECT_TRUE(pd.block().feeds_through(pd.block().find_output("u_unsat"), 0));
  testing::BlockHarness i_only("PID", {{"Kp", "0"}, {"Ki", "2"}, {"Kd", "0"}});
  EXPECT_FALSE(i_only.block().feeds_through(0, 0));
  EXPECT_FALSE(i_only.block().feeds_through(1, 0));
  // Without feedthrough the outputs must not read e (it may not be computed yet).
  i_only.set_state("I", 0.75);
  i_only.set_input("e", std::numeric_limits<double>::quiet_NaN());
  i_only.compute_outputs(0.0);
  EXPECT_EQ(i_only.output("u"), 0.75);
  // The derivatives do read it: dI/dt = Ki*e.
  i_only.set_input("e", 0.5);
  i_only.derivatives(0.0);
  EXPECT_EQ(i_only.derivative("I"), 1.0);
}

TEST(Pid, FilterStateNominalScalesWithKd) {
  testing::BlockHarness h("PID", {{"Kp", "1"}, {"Ki", "1"}, {"Kd", "16.98"}});
  EXPECT_DOUBLE_EQ(h.block().states()[1].nominal, 1.698);
  testing::BlockHarness no_d("PID", {{"Kp", "1"}, {"Ki", "1"}, {"Kd", "0"}});
  EXPECT_GT(no_d.block().states()[1].nominal, 0.0);
}

TEST(Pid, RejectsBadParameters) {
  const std::map<std::string, std::string> gains{{"Kp", "1"}, {"Ki", "1"}, {"Kd", "1"}};
  auto with = [&](std::string name, std::string value) {
    auto p = gains;
    p[name] = value;
    return p;
  };
  auto limits = gains;
  limits["umin"] = "10";
  limits["umax"] = "-10";
  EXPECT_TRUE(test_support::rejects_param("PID", limits, "umin", "below 'umax'"));
  EXPECT_TRUE(test_support::rejects_param("PID", with("anti_windup", "conditional"), "anti_windup",
                                          "one of back-calculation, clamping, none"));
  EXPECT_TRUE(test_support::rejects_param("PID", with("N", "0"), "N", "> 0"));
  EXPECT_TRUE(test_support::rejects_param("PID", with("Kb", "-1"), "Kb", ">= 0"));
  EXPECT_TRUE(test_support::rejects_param("PID", with("Kd", "inf"), "Kd", "not finite"));
  EXPECT_TRUE(test_support::rejects_param("PID", {{"Kp", "1"}, {"Ki", "1"}}, "Kd", "missing"));
}

}  // namespace
}  // namespace blocksim::blocks

namespace blocksim::blocks {
namespace pid_test {

testing::BlockHarness setpoint_pid(std::map<std::string, std::string> extra = {}) {
  std::map<std::string, std::string> p{{"Kp", "2"}, {"Ki", "3"}, {"Kd", "0.5"}, {"N", "10"}, {"umin", "-5"},
                                       {"umax", "5"}, {"structure", "setpoint"}, {"b", "0.5"}, {"c", "0"}};
  for (auto& [k, v] : extra) p[k] = v;
  return testing::BlockHarness("PID", p);
}

// ep = b r - y, ei = r - y, ed = c r - y (Astrom & Hagglund's setpoint weighting).
TEST(Pid, SetpointWeightsActOnTheirOwnTerms) {
  auto h = setpoint_pid();
  h.set_input("r", 1.0);
  h.set_input("y", 0.2);
  h.set_state("I", 0.1);
  h.set_state("F", 0.05);
  h.derivatives(0);
  // u_pre = 2*(0.5 - 0.2) + 0.1 + 10*(0.5*(-0.2) - 0.05) = 0.6 + 0.1 - 1.5 = -0.8
  EXPECT_DOUBLE_EQ(h.output("u_unsat"), -0.8);
  EXPECT_DOUBLE_EQ(h.derivative("I"), 3 * 0.8);
  EXPECT_DOUBLE_EQ(h.derivative("F"), 10 * (0.5 * -0.2 - 0.05));
}

// c = 0: a setpoint step moves u by Kp*b only, no derivative kick.
TEST(Pid, DerivativeOnMeasurementHasNoSetpointKick) {
  auto h = setpoint_pid();
  h.set_input("y", 0.0);
  h.set_input("r", 0.0);
  h.compute_outputs(0);
  const double before = h.output("u");
  h.set_input("r", 1.0);
  h.compute_outputs(0);
  EXPECT_DOUBLE_EQ(h.output("u") - before, 2 * 0.5);
}

TEST(Pid, FeedForwardAddsBeforeTheLimitsAndTrackingPullsTheIntegrator) {
  auto h = setpoint_pid({{"feedforward", "true"}, {"tracking", "true"}, {"Kt", "4"}});
  h.set_input("r", 0.0);
  h.set_input("y", 0.0);
  h.set_input("uff", 7.0);
  h.set_input("track", 1.0);
  h.derivatives(0);
  EXPECT_DOUBLE_EQ(h.output("u_unsat"), 7.0);
  EXPECT_DOUBLE_EQ(h.output("u"), 5.0);
  // Back-calculation Kb (u - u_pre) = 1*(5 - 7) plus tracking Kt (track - u) = 4*(1 - 5).
  EXPECT_DOUBLE_EQ(h.derivative("I"), -2.0 - 16.0);
  for (double uff : {1.0, 7.0, -9.0}) {
    h.set_input("uff", uff);
    h.set_input("r", 0.3);
    h.set_input("y", -0.4);
    EXPECT_TRUE(testing::partials_mismatches(h, 0).empty()) << uff;
  }
}

TEST(Pid, ErrorStructureKeepsItsSinglePort) {
  testing::BlockHarness h("PID", {{"Kp", "1"}, {"Ki", "0"}, {"Kd", "0"}});
  EXPECT_EQ(h.block().inputs().size(), 1u);
  EXPECT_EQ(h.block().inputs()[0].name, "e");
}

}  // namespace
}  // namespace blocksim::blocks
