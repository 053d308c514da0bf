#include "blocks/math/math_function.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace math_function_test {

using testing::BlockHarness;

double unary(const std::string& f, double u) {
  BlockHarness h("MathFunction", {{"function", f}});
  h.set_input("u", u);
  h.compute_outputs(0);
  return h.output("y");
}

double binary(const std::string& f, double a, double b) {
  BlockHarness h("MathFunction", {{"function", f}});
  h.set_input("u1", a);
  h.set_input("u2", b);
  h.compute_outputs(0);
  return h.output("y");
}

TEST(MathFunction, UnaryFunctions) {
  EXPECT_DOUBLE_EQ(unary("exp", 1.0), std::exp(1.0));
  EXPECT_DOUBLE_EQ(unary("log", std::exp(2.0)), 2.0);
  EXPECT_DOUBLE_EQ(unary("log10", 1000.0), 3.0);
  EXPECT_DOUBLE_EQ(unary("sqrt", 2.25), 1.5);
  EXPECT_DOUBLE_EQ(unary("square", -3.0), 9.0);
  EXPECT_DOUBLE_EQ(unary("reciprocal", 4.0), 0.25);
}

TEST(MathFunction, BinaryFunctionsFollowMatlab) {
  EXPECT_DOUBLE_EQ(binary("pow", 2.0, 10.0), 1024.0);
  EXPECT_DOUBLE_EQ(binary("pow", -2.0, 3.0), -8.0);
  EXPECT_DOUBLE_EQ(binary("hypot", 3.0, 4.0), 5.0);
  // MATLAB: mod(-7, 3) = 2 (sign of the divisor), rem(-7, 3) = -1 (sign of the dividend).
  EXPECT_DOUBLE_EQ(binary("mod", -7.0, 3.0), 2.0);
  EXPECT_DOUBLE_EQ(binary("rem", -7.0, 3.0), -1.0);
  EXPECT_DOUBLE_EQ(binary("mod", 7.0, -3.0), -2.0);
  EXPECT_DOUBLE_EQ(binary("rem", 7.0, -3.0), 1.0);
  EXPECT_DOUBLE_EQ(binary("mod", 6.0, 3.0), 0.0);
}

// Outside the domain the output is NaN, which the engine reports as a non-finite output.
TEST(MathFunction, DomainViolationsGiveNaN) {
  EXPECT_TRUE(std::isnan(unary("log", -1.0)));
  EXPECT_TRUE(std::isnan(unary("log", 0.0)));
  EXPECT_TRUE(std::isnan(unary("sqrt", -1e-9)));
  EXPECT_TRUE(std::isnan(unary("reciprocal", 0.0)));
  EXPECT_TRUE(std::isnan(binary("pow", -2.0, 0.5)));
  EXPECT_TRUE(std::isnan(binary("mod", 1.0, 0.0)));
  EXPECT_TRUE(std::isnan(binary("rem", 1.0, 0.0)));
}

// The quotient is a mode: held until the crossing, then absolute (idempotent).
TEST(MathFunction, ModHoldsItsQuotientUntilTheCrossing) {
  BlockHarness h("MathFunction", {{"function", "mod"}});
  h.set_follow_modes(false);
  h.set_input("u1", 2.5);
  h.set_input("u2", 1.0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("quotient"), 2);
  h.set_input("u1", 3.2);  // past 3, not located yet: the sawtooth continues smoothly
  h.compute_outputs(0);
  EXPECT_NEAR(h.output("y"), 1.2, 1e-15);
  const std::vector<double> g = h.zero_crossings(0);  // low: w - 2, high: w - 3
  EXPECT_NEAR(g[0], 1.2, 1e-15);
  EXPECT_NEAR(g[1], 0.2, 1e-15);
  h.set_input("u1", 3.0);
  h.set_crossing("quotient_high", 1);
  h.update_modes(0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("quotient"), 3);
  h.clear_crossings();
  h.set_input("u1", -7.5);  // several periods at once
  h.update_modes(0);
  EXPECT_EQ(h.mode("quotient"), -8);
  h.compute_outputs(0);
  EXPECT_DOUBLE_EQ(h.output("y"), 0.5);
}

TEST(MathFunction, RemAroundZeroSpansMinusOneToOne) {
  BlockHarness h("MathFunction", {{"function", "rem"}});
  h.set_follow_modes(false);
  h.set_input("u1", 0.5);
  h.set_input("u2", 1.0);
  h.update_modes(0);
  EXPECT_EQ(h.mode("quotient"), 0);
  const std::vector<double> g = h.zero_crossings(0);  // low: w + 1, high: w - 1
  EXPECT_DOUBLE_EQ(g[0], 1.5);
  EXPECT_DOUBLE_EQ(g[1], -0.5);
  h.set_input("u1", -1.0);
  h.set_crossing("quotient_low", -1);
  h.update_modes(0);
  EXPECT_EQ(h.mode("quotient"), -1);
}

TEST(MathFunction, PartialsAgreeWithDifferences) {
  for (const char* f : {"exp", "log", "log10", "sqrt", "square", "reciprocal"}) {
    BlockHarness h("MathFunction", {{"function", f}});
    h.set_input("u", std::vector{0.7, 2.3});
    EXPECT_TRUE(testing::partials_mismatches(h, 0).empty()) << f;
  }
  for (const char* f : {"pow", "hypot", "mod", "rem"}) {
    BlockHarness h("MathFunction", {{"function", f}});
    h.set_input("u1", std::vector{0.7, 2.3});
    h.set_input("u2", 1.3);  // scalar, applied to both
    EXPECT_TRUE(testing::partials_mismatches(h, 0).empty()) << f;
  }
}

TEST(MathFunction, RejectsAnUnknownFunction) {
  EXPECT_TRUE(test_support::rejects_param("MathFunction", {{"function", "ln"}}, "function",
                                          "unknown function 'ln'.*log"));
}

}  // namespace
}  // namespace blocksim::blocks
