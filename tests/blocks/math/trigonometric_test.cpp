#include "blocks/math/trigonometric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim::blocks {
namespace trigonometric_test {

TEST(Trigonometric, FunctionsAndTheirPartials) {
  const double pi = std::numbers::pi;
  const std::vector<std::pair<std::string, double>> cases{
      {"sin", std::sin(0.4)}, {"cos", std::cos(0.4)}, {"tan", std::tan(0.4)}, {"asin", std::asin(0.4)},
      {"acos", std::acos(0.4)}, {"atan", std::atan(0.4)}, {"sinh", std::sinh(0.4)}, {"cosh", std::cosh(0.4)},
      {"tanh", std::tanh(0.4)}, {"asinh", std::asinh(0.4)}, {"atanh", std::atanh(0.4)}};
  for (const auto& [f, want] : cases) {
    testing::BlockHarness h("Trigonometric", {{"function", f}});
    h.set_input("u", 0.4);
    h.compute_outputs(0);
    EXPECT_DOUBLE_EQ(h.output("y"), want) << f;
    EXPECT_TRUE(testing::partials_mismatches(h, 0).empty()) << f;
  }
  testing::BlockHarness a("Trigonometric", {{"function", "atan2"}});
  a.set_input("u1", 1.0);
  a.set_input("u2", -1.0);
  a.compute_outputs(0);
  EXPECT_DOUBLE_EQ(a.output("y"), 3 * pi / 4);
  EXPECT_TRUE(testing::partials_mismatches(a, 0).empty());
  testing::BlockHarness ac("Trigonometric", {{"function", "acosh"}});
  ac.set_input("u", 0.5);
  ac.compute_outputs(0);
  EXPECT_TRUE(std::isnan(ac.output("y")));
}

}  // namespace
}  // namespace blocksim::blocks
