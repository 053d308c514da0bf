#include "blocks/continuous/zero_pole.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace zero_pole_test {

// (s + 1)(s^2 + 2s + 5): roots -1, -1 +- 2i.
TEST(ZeroPole, ExpandsConjugatePairsIntoRealCoefficients) {
  const std::vector<double> c = ZeroPole::expand_roots({-1, -1, -1}, {0, 2, -2}, "poles");
  ASSERT_EQ(c.size(), 4u);
  const std::vector<double> want{1, 3, 7, 5};
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(c[i], want[i], 1e-14);
  EXPECT_THROW(ZeroPole::expand_roots({-1}, {2}, "poles"), ParamError);
}

// H(s) = 2 (s + 3) / ((s + 1)(s + 2)): the DC gain is H(0) = 3, and the realisation's
// steady state for a constant u is x = -A^-1 B u, so its output is H(0) u.
TEST(ZeroPole, HasTheTransferFunctionsDcGain) {
  testing::BlockHarness h("ZeroPole", {{"zeros", "-3"}, {"poles", "-1, -2"}, {"K", "2"}});
  // Controllable canonical form of (2s + 6)/(s^2 + 3s + 2): steady state x0 = u/2, x1 = 0.
  h.set_input("u", 1.0);
  h.states() = {0.5, 0.0};
  const std::vector<double> dx = h.derivatives(0);
  EXPECT_NEAR(dx[0], 0.0, 1e-15);
  EXPECT_NEAR(dx[1], 0.0, 1e-15);
  EXPECT_NEAR(h.output("y"), 3.0, 1e-14);
  EXPECT_FALSE(h.block().feeds_through(0, 0));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
}

TEST(ZeroPole, RejectsMoreZerosThanPoles) {
  EXPECT_TRUE(test_support::rejects_param("ZeroPole", {{"zeros", "1, 2"}, {"poles", "-1"}}, "zeros", "improper"));
  EXPECT_TRUE(test_support::rejects_param("ZeroPole", {{"poles", "-1, -1"}, {"poles_imag", "1, 1"}}, "poles",
                                          "conjugate pairs"));
}

}  // namespace
}  // namespace blocksim::blocks
