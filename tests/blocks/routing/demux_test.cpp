#include "blocks/routing/demux.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace demux_test {

TEST(Demux, SplitsIntoScalars) {
  testing::BlockHarness h("Demux", {{"outputs", "3"}});
  h.set_input("u", std::vector{7.0, 8.0, 9.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output("y1"), 7.0);
  EXPECT_EQ(h.output("y2"), 8.0);
  EXPECT_EQ(h.output("y3"), 9.0);
  EXPECT_EQ(h.output_vec("y3").size(), 1u);
  for (int out = 0; out < 3; ++out) EXPECT_TRUE(h.block().feeds_through(out, 0));
}

TEST(Demux, InputWidthIsFixedByOutputs) {
  testing::BlockHarness h("Demux");
  EXPECT_EQ(h.block().inputs()[0].width.fixed, 2);
  EXPECT_FALSE(h.block().inputs()[0].width.inherit);
  EXPECT_THROW(h.set_input("u", std::vector{1.0, 2.0, 3.0}), std::invalid_argument);
}

TEST(Demux, RejectsNoOutputs) {
  EXPECT_TRUE(test_support::rejects_param("Demux", {{"outputs", "0"}}, "outputs", "between 1 and 10000 ports"));
}

}  // namespace
}  // namespace blocksim::blocks
