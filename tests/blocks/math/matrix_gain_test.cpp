#include "blocks/math/matrix_gain.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace matrix_gain_test {

TEST(MatrixGain, MultipliesByTheRowMajorMatrix) {
  testing::BlockHarness h("MatrixGain", {{"K", "[1 2 3; 0 -1 0]"}, {"rows", "2"}});
  h.set_input("u", std::vector{1.0, 10.0, 100.0});
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{321.0, -10.0}));
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
  EXPECT_TRUE(test_support::rejects_param("MatrixGain", {{"K", "1, 2, 3"}, {"rows", "2"}}, "K", "not a multiple"));
}

}  // namespace
}  // namespace blocksim::blocks
