// Expressions: the fast path for numbers, names and negated ones gives what
// muparser gives, and everything else still goes to muparser.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "framework/error.h"
#include "framework/expression.h"

namespace blocksim {
namespace expression_test {

using ::testing::HasSubstr;

std::optional<double> names(const std::string& n) {
  if (n == "Kp") return 126.82;
  if (n == "umax") return 10.0;
  if (n == "x_0") return -0.25;
  return std::nullopt;
}

// Wrapped in parentheses a text is no longer "simple": muparser evaluates it.
double by_muparser(const std::string& text) { return evaluate_expression("(" + text + ")", names); }

TEST(Expression, SimpleFormsAgreeWithMuparser) {
  for (const char* text : {"0.35", "1e5", "3.158e-4", "1E+3", ".5", "2.", "0", "  7  ", "-1", "-0.5", "- 2", "Kp",
                           " umax ", "-umax", "x_0", "-x_0", "pi", "e", "-pi", "123456789012345678"}) {
    EXPECT_EQ(evaluate_expression(text, names), by_muparser(text)) << text;
    EXPECT_EQ(evaluate_expressions(text, names), std::vector<double>{by_muparser(text)}) << text;
  }
  EXPECT_EQ(evaluate_expression("inf", names), std::numeric_limits<double>::infinity());
  EXPECT_EQ(evaluate_expression("-inf", names), -std::numeric_limits<double>::infinity());
}

TEST(Expression, OtherFormsStillEvaluate) {
  EXPECT_DOUBLE_EQ(evaluate_expression("pi*0.015^2/4", names), M_PI * 0.015 * 0.015 / 4);
  EXPECT_DOUBLE_EQ(evaluate_expression("-umax*2", names), -20.0);
  EXPECT_EQ(evaluate_expressions("1, -umax, Kp", names), (std::vector<double>{1, -10, 126.82}));
  EXPECT_DOUBLE_EQ(evaluate_expression("1e-3", names), 1e-3);
}

// A parameter named like a constant means the parameter, in the fast path and in
// muparser alike; without one, the constant. Function names need a parenthesis, so
// `sin` may be a parameter too.
TEST(Expression, ParametersShadowTheBuiltInConstants) {
  auto shadowing = [](const std::string& n) -> std::optional<double> {
    if (n == "e") return 0.8;
    if (n == "pi") return 3.0;
    if (n == "inf") return 1e6;
    if (n == "_e") return 2.0;
    if (n == "sin") return 5.0;
    return std::nullopt;
  };
  for (const char* text : {"e", "-e", " e ", "(e)"}) EXPECT_EQ(std::abs(evaluate_expression(text, shadowing)), 0.8) << text;
  EXPECT_EQ(evaluate_expression("2*e", shadowing), 1.6);
  EXPECT_EQ(evaluate_expression("pi", shadowing), 3.0);
  EXPECT_EQ(evaluate_expression("pi*2", shadowing), 6.0);
  EXPECT_EQ(evaluate_expression("inf/2", shadowing), 5e5);
  EXPECT_EQ(evaluate_expression("_e + 1", shadowing), 3.0);
  EXPECT_EQ(evaluate_expressions("e, pi", shadowing), (std::vector<double>{0.8, 3.0}));
  EXPECT_DOUBLE_EQ(evaluate_expression("sin*sin(0.5)", shadowing), 5.0 * std::sin(0.5));
  EXPECT_DOUBLE_EQ(evaluate_expression("e*2", names), 2 * M_E);
  EXPECT_DOUBLE_EQ(evaluate_expression("_pi", names), M_PI);
  EXPECT_EQ(evaluate_expression("inf*2", names), std::numeric_limits<double>::infinity());
  // The names list keeps them: a dependency on a parameter `e` must be seen.
  EXPECT_EQ(expression_names("2*e + pi*x"), (std::vector<std::string>{"e", "pi", "x"}));
}

TEST(Expression, ErrorsAreMuparsers) {
  try {
    evaluate_expression("foo", names);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown name 'foo' in 'foo'"));
  }
  try {
    evaluate_expression("-foo", names);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown name 'foo' in '-foo'"));
  }
  EXPECT_THROW(evaluate_expression("1e", names), ParamError);
  EXPECT_THROW(evaluate_expression("1.2.3", names), ParamError);
  EXPECT_THROW(evaluate_expression("-", names), ParamError);
  EXPECT_THROW(evaluate_expression("--1", names), ParamError);  // muparser takes one unary minus
  EXPECT_THROW(evaluate_expression("", names), ParamError);
  EXPECT_THROW(evaluate_expression("Kp", NameLookup{}), ParamError);
}

}  // namespace
}  // namespace blocksim
