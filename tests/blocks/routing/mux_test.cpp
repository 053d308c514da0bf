#include "blocks/routing/mux.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace mux_test {

TEST(Mux, ConcatenatesInOrder) {
  testing::BlockHarness h("Mux", {{"inputs", "3"}});
  h.set_input("in1", std::vector{1.0, 2.0});
  h.set_input("in2", 3.0);
  h.set_input("in3", std::vector{4.0, 5.0, 6.0});
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}));
  EXPECT_TRUE(h.block().outputs_decl()[0].width.sum_of_inputs);
  for (int in = 0; in < 3; ++in) EXPECT_TRUE(h.block().feeds_through(0, in));
}

TEST(Mux, DefaultsToTwoInputs) {
  testing::BlockHarness h("Mux");
  EXPECT_EQ(h.block().inputs().size(), 2u);
  h.set_input("in1", 0.5);
  h.set_input("in2", -0.5);
  h.compute_outputs(0.0);
  EXPECT_EQ(h.output_vec("y"), (std::vector{0.5, -0.5}));
}

TEST(Mux, RejectsNoInputs) {
  EXPECT_TRUE(test_support::rejects_param("Mux", {{"inputs", "0"}}, "inputs", "between 1 and 10000 ports"));
  // A million inputs hung in the duplicate-name search; 1e9 grew past 2 GB.
  EXPECT_TRUE(test_support::rejects_param("Mux", {{"inputs", "10001"}}, "inputs", "between 1 and 10000 ports, got 10001"));
}

}  // namespace
}  // namespace blocksim::blocks
