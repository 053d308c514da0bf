#include "blocks/math/product.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace product_test {

TEST(Product, MultipliesAndDivides) {
  testing::BlockHarness h("Product", {{"ops", "*/*"}});
  h.set_input("in1", std::vector{6.0, -3.0});
  h.set_input("in2", std::vector{2.0, 4.0});
  h.set_input("in3", std::vector{0.5, 2.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.5, -1.5}));
}

TEST(Product, LeadingDivideIsAReciprocal) {
  testing::BlockHarness h("Product", {{"ops", "/"}});
  h.set_input("in1", 4.0);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), 0.25);
}

TEST(Product, DefaultMultipliesTwoInputs) {
  testing::BlockHarness h("Product");
  h.set_input("in1", 3.0);
  h.set_input("in2", -2.5);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y"), -7.5);
  EXPECT_TRUE(h.block().feeds_through(0, 0));
  EXPECT_TRUE(h.block().feeds_through(0, 1));
}

TEST(Product, RejectsOtherCharacters) {
  EXPECT_TRUE(
      test_support::rejects_param("Product", {{"ops", "*+"}}, "ops", "only the characters"));
}

TEST(Product, ChecksThatInputWidthsAgree) {
  testing::BlockHarness h("Product", {{"ops", "*/"}});
  EXPECT_EQ(h.block().check_widths(std::vector<int>{3, 3}), "");
  EXPECT_THAT(h.block().check_widths(std::vector<int>{1, 3}),
              ::testing::HasSubstr("'in1' has width 1 and 'in2' has width 3"));
}

}  // namespace
}  // namespace blocksim::blocks
