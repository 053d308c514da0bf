#include "models/pneumatic/chamber.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "framework/error.h"
#include "framework/testing/block_harness.h"

namespace blocksim::pneumatic {
namespace chamber_test {

constexpr double kAA = 0.00017671458676442585;  // pi*0.015^2/4
constexpr double kAB = 0.0001484402528821177;   // pi*(0.015^2 - 0.006^2)/4
const std::map<std::string, std::string> kSideA = {{"side", "A"}, {"area", "pi*0.015^2/4"}};
const std::map<std::string, std::string> kSideB = {{"side", "B"},
                                                   {"area", "pi*(0.015^2 - 0.006^2)/4"}};

double rate(const std::map<std::string, std::string>& params, double P, double mdot, double x,
            double v) {
  testing::BlockHarness h("Chamber", params);
  h.set_state("P", P);
  h.set_input("mdot", mdot);
  h.set_input("x", x);
  h.set_input("v", v);
  return h.derivatives(0.0).at(0);
}

TEST(Chamber, SideARateByHand) {
  // V = AA*0.1 + 5e-6 = 2.26715e-5; dP/dt = 1.4*287*293.15/V*1e-3 - 1.4*2e5/V*AA*0.2
  EXPECT_NEAR(rate(kSideA, 2e5, 1e-3, 0.1, 0.2), 4758919.780194823, 1e-3);
}

TEST(Chamber, SideBRateByHand) {
  // V = AB*(0.5 - 0.1) + 5e-6 = 6.43761e-5; dP/dt = 1.4*287*293.15/V*1e-3 + 1.4*2e5/V*AB*0.2
  EXPECT_NEAR(rate(kSideB, 2e5, 1e-3, 0.1, 0.2), 1958806.4810262537, 1e-3);
}

TEST(Chamber, CompressionSigns) {
  // Sealed chambers: A compresses when the piston retracts (v < 0), B when it extends.
  EXPECT_GT(rate(kSideA, 1e5, 0.0, 0.25, -0.1), 0.0);
  EXPECT_LT(rate(kSideA, 1e5, 0.0, 0.25, +0.1), 0.0);
  EXPECT_GT(rate(kSideB, 1e5, 0.0, 0.25, +0.1), 0.0);
  EXPECT_LT(rate(kSideB, 1e5, 0.0, 0.25, -0.1), 0.0);
  // Pure compression, A at x = 0.25: k*P*AA*|v|/V with V = AA*0.25 + 5e-6.
  EXPECT_NEAR(rate(kSideA, 1e5, 0.0, 0.25, -0.1),
              1.4 * 1e5 * kAA * 0.1 / (kAA * 0.25 + 5e-6), 1e-6);
  EXPECT_EQ(rate(kSideA, 1e5, 0.0, 0.25, 0.0), 0.0);
}

TEST(Chamber, VolumeLaw) {
  testing::BlockHarness a("Chamber", kSideA);
  testing::BlockHarness b("Chamber", kSideB);
  for (double x : {0.0, 0.1, 0.25, 0.5}) {
    a.set_input("x", x);
    b.set_input("x", x);
    a.compute_outputs(0.0);
    b.compute_outputs(0.0);
    EXPECT_NEAR(a.output("V"), kAA * x + 5e-6, 1e-18) << x;
    EXPECT_NEAR(b.output("V"), kAB * (0.5 - x) + 5e-6, 1e-18) << x;
  }
  // End volume = dead volume.
  a.set_input("x", 0.0);
  a.compute_outputs(0.0);
  EXPECT_NEAR(a.output("V"), 5e-6, 1e-20);
}

TEST(Chamber, VolumeStaysPositiveFarPastTheStop) {
  testing::BlockHarness a("Chamber", kSideA);
  a.set_input("x", -1.0);
  a.compute_outputs(0.0);
  EXPECT_NEAR(a.output("V"), 5e-9, 1e-22);
  // A millimetre past the stop the physical law still holds (floor inactive).
  a.set_input("x", -1e-3);
  a.compute_outputs(0.0);
  EXPECT_NEAR(a.output("V"), 5e-6 - kAA * 1e-3, 1e-18);
}

TEST(Chamber, StateOutputAndFeedthrough) {
  testing::BlockHarness h("Chamber", {{"side", "B"}, {"area", "1e-4"}, {"P0", "3e5"}});
  EXPECT_EQ(h.state("P"), 3e5);
  EXPECT_EQ(h.block().states().at(0).nominal, 1e5);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("P"), 3e5);
  const Block& b = h.block();
  const int P = b.find_output("P"), V = b.find_output("V");
  for (const char* in : {"mdot", "x", "v"}) EXPECT_FALSE(b.feeds_through(P, b.find_input(in)));
  EXPECT_TRUE(b.feeds_through(V, b.find_input("x")));
  EXPECT_FALSE(b.feeds_through(V, b.find_input("mdot")));
  EXPECT_FALSE(b.feeds_through(V, b.find_input("v")));
}

TEST(Chamber, AreaIsRequiredAndSideChecked) {
  try {
    testing::BlockHarness h("Chamber", {{"side", "B"}});
    FAIL() << "a chamber without area was accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.param(), "area");
  }
  try {
    testing::BlockHarness h("Chamber", {{"side", "C"}, {"area", "1e-4"}});
    FAIL() << "side C was accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.param(), "side");
  }
}

}  // namespace
}  // namespace blocksim::pneumatic
