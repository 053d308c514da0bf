#include "blocks/math/polynomial.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"

namespace blocksim::blocks {
namespace polynomial_test {

TEST(Polynomial, EvaluatesDescendingCoefficientsElementwise) {
  testing::BlockHarness h("Polynomial", {{"coefficients", "2, -3, 0, 5"}});  // 2u^3 - 3u^2 + 5
  h.set_input("u", std::vector{0.0, 1.0, -2.0});
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{5.0, 4.0, -23.0}));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  auto p = h.partials(0);
  EXPECT_DOUBLE_EQ(p.at(2, 2), 6 * 4.0 - 6 * -2.0);  // 6u^2 - 6u at -2
}

}  // namespace
}  // namespace blocksim::blocks
