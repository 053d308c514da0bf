#include "blocks/discontinuities/saturation.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace {

TEST(Saturation, ClampsEveryElement) {
  testing::BlockHarness h("Saturation");
  h.set_input("u", std::vector{-3.0, 0.5, 2.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-1.0, 0.5, 1.0}));
  EXPECT_TRUE(h.block().feeds_through(0, 0));
}

TEST(Saturation, OneSidedLimit) {
  testing::BlockHarness h("Saturation", {{"lower", "-inf"}, {"upper", "10"}});
  h.set_input("u", std::vector{-1e9, 12.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-1e9, 10.0}));
}

TEST(Saturation, RejectsLowerAboveUpper) {
  EXPECT_TRUE(test_support::rejects_param("Saturation", {{"lower", "2"}, {"upper", "1"}}, "lower",
                                          "above 'upper'.*swap"));
  EXPECT_TRUE(test_support::rejects_param("Saturation", {{"upper", "0/0"}}, "upper", "not finite"));
}

}  // namespace
}  // namespace blocksim::blocks
