#include "blocks/math/fcn.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>

#include "framework/model/param_binding.h"
#include "framework/registry.h"
#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace fcn_test {

using std::numbers::pi;

TEST(Fcn, EvaluatesSeveralInputs) {
  testing::BlockHarness h("Fcn", {{"expr", "u1*sin(u2) + in3"}, {"inputs", "3"}});
  h.set_input("in1", 2.0);
  h.set_input("in2", pi / 6);
  h.set_input("in3", 0.25);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), 1.25, 1e-12);
  // Evaluated afresh each time, not cached from the first call.
  h.set_input("in1", -4.0);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), -1.75, 1e-12);
  for (int in = 0; in < 3; ++in) EXPECT_TRUE(h.block().feeds_through(0, in));
}

TEST(Fcn, OneInputIsCalledU) {
  testing::BlockHarness h("Fcn", {{"expr", "2*u + u1 + pi"}});
  ASSERT_EQ(h.block().find_input("u"), 0);
  h.set_input("u", 1.5);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), 4.5 + pi, 1e-12);
}

TEST(Fcn, KnowsEAndConditionals) {
  testing::BlockHarness h("Fcn", {{"expr", "u > 0 ? e^u : -1"}});
  h.set_input("u", 1.0);
  h.compute_outputs(0.0);
  EXPECT_NEAR(h.output("y"), std::numbers::e, 1e-12);
  h.set_input("u", -3.0);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), -1.0);
}

// Built as the loader builds it: the names that are not inputs come from the scope.
std::unique_ptr<Block> fcn_in_scope(const std::map<std::string, std::string>& params, const NameLookup& scope) {
  const BlockType& t = Registry::instance().get("Fcn");
  return t.create(bind_params(t.schema, params, scope));
}

std::optional<double> scope(const std::string& name) {
  if (name == "K") return 3.0;
  if (name == "x0") return 0.5;
  if (name == "e") return 2.0;  // shadows Euler's number
  if (name == "u" || name == "u1" || name == "in2") return 100.0;  // inputs win over these
  return std::nullopt;
}

TEST(Fcn, ReadsParametersOfItsScope) {
  testing::BlockHarness h(fcn_in_scope({{"expr", "K*u^2 + x0 + e"}}, scope));
  h.set_input("u", 2.0);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 3.0 * 4.0 + 0.5 + 2.0);
  testing::BlockHarness two(fcn_in_scope({{"expr", "u1*K - in2 + pi"}, {"inputs", "2"}}, scope));
  two.set_input("in1", 1.0);
  two.set_input("in2", 0.25);
  two.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(two.output("y"), 3.0 - 0.25 + pi);
}

TEST(Fcn, InputNamesAreItsOwn) {
  for (const char* own : {"u", "u1", "u12", "in1", "in30"}) EXPECT_TRUE(Fcn::is_input_name(own)) << own;
  for (const char* other : {"K", "ux", "in", "inx", "u_1", "x0", "e"}) EXPECT_FALSE(Fcn::is_input_name(other)) << other;
}

TEST(Fcn, RejectsBadExpressions) {
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "K*u + x"}}, "expr",
                                          "unknown name 'K'.*parameters in scope"));
  try {
    fcn_in_scope({{"expr", "K*u + Kx"}}, scope);
    FAIL() << "Kx is neither an input nor in scope";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.param(), "expr");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown name 'Kx'"));
  }
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "x + 1"}}, "expr",
                                          "cannot compile 'x \\+ 1'.*u, u1, in1"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "u*("}}, "expr", "cannot compile"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "u2"}, {"inputs", "1"}}, "expr",
                                          "cannot compile"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {{"expr", "u, 1"}}, "expr", "one value"));
  EXPECT_TRUE(test_support::rejects_param("Fcn", {}, "expr", "missing"));
  EXPECT_TRUE(
      test_support::rejects_param("Fcn", {{"expr", "u"}, {"inputs", "0"}}, "inputs", "between 1 and 10000 ports"));
  EXPECT_TRUE(
      test_support::rejects_param("Fcn", {{"expr", "u1"}, {"inputs", "1e9"}}, "inputs", "between 1 and 10000 ports, got 1e\\+09"));
}

}  // namespace
}  // namespace blocksim::blocks
