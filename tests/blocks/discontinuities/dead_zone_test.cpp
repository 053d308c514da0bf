#include "blocks/discontinuities/dead_zone.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace dead_zone_test {

TEST(DeadZone, ZeroInsideShiftedOutside) {
  testing::BlockHarness h("DeadZone");
  h.set_input("u", std::vector{-2.0, -0.5, 0.0, 0.3, 0.5, 2.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-1.5, 0.0, 0.0, 0.0, 0.0, 1.5}));
  EXPECT_TRUE(h.block().feeds_through(0, 0));
}

TEST(DeadZone, AsymmetricBand) {
  testing::BlockHarness h("DeadZone", {{"start", "-1"}, {"end", "0.25"}});
  h.set_input("u", std::vector{-1.5, 1.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{-0.5, 0.75}));
}

TEST(DeadZone, RejectsStartAboveEnd) {
  EXPECT_TRUE(test_support::rejects_param("DeadZone", {{"start", "1"}, {"end", "0"}}, "start",
                                          "above 'end'"));
}

}  // namespace
}  // namespace blocksim::blocks
