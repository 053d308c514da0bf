#include "blocks/math/bias.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"

namespace blocksim::blocks {
namespace bias_test {

TEST(Bias, AddsToEveryElement) {
  testing::BlockHarness h("Bias", {{"bias", "1.5"}});
  h.set_input("u", std::vector{-1.0, 2.0});
  h.compute_outputs(0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{0.5, 3.5}));
  EXPECT_DOUBLE_EQ(h.partials(0).at(1, 1), 1.0);
}

}  // namespace
}  // namespace blocksim::blocks
