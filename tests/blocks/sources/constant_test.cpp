#include "blocks/sources/constant.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace constant_test {

TEST(Constant, OutputsItsValueWithItsWidth) {
  testing::BlockHarness h("Constant", {{"value", "1, -2, 3.5"}});
  h.compute_outputs(7.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.0, -2.0, 3.5}));
  EXPECT_EQ(h.block().outputs_decl()[0].width.fixed, 3);
}

TEST(Constant, DefaultsToOneAndHasNoInputs) {
  testing::BlockHarness h("Constant");
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), std::vector{1.0});
  EXPECT_TRUE(h.block().inputs().empty());
  EXPECT_FALSE(h.block().outputs_decl()[0].depends.all);
}

TEST(Constant, RejectsEmptyValue) {
  EXPECT_TRUE(
      test_support::rejects_param("Constant", {{"value", ""}}, "value", "must not be empty"));
}

}  // namespace
}  // namespace blocksim::blocks
