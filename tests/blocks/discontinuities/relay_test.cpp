#include "blocks/discontinuities/relay.h"

#include <gtest/gtest.h>

#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace relay_test {

TEST(Relay, HysteresisFollowingItsInput) {
  testing::BlockHarness h("Relay", {{"on_point", "1"}, {"off_point", "-1"}, {"on_value", "5"}, {"off_value", "-5"}});
  h.set_input("u", 0.0);
  h.initialize(0);
  std::vector<double> out;
  // Up to 2 (on at 1), down through 0 (still on), to -1 (off), back to 0 (still off).
  for (double u : {0.5, 1.0, 2.0, 0.0, -0.5, -1.0, 0.0}) {
    h.set_input("u", u);
    h.compute_outputs(0);
    out.push_back(h.output("y"));
  }
  EXPECT_EQ(out, (std::vector<double>{-5, 5, 5, 5, 5, -5, -5}));
}

TEST(Relay, StartsOnAboveTheOnPoint) {
  testing::BlockHarness h("Relay", {{"on_point", "0.5"}, {"off_point", "-0.5"}});
  h.set_input("u", 0.7);
  h.initialize(0);
  EXPECT_EQ(h.mode("on"), 1);
}

TEST(Relay, SurfaceIsTheEdgeThatWouldFlipIt) {
  testing::BlockHarness h("Relay", {{"on_point", "1"}, {"off_point", "-1"}});
  h.set_follow_modes(false);
  h.set_input("u", 0.25);
  EXPECT_EQ(h.zero_crossings(0), (std::vector{0.25 - 1}));  // off: u - on_point
  h.set_mode("on", 1);
  EXPECT_EQ(h.zero_crossings(0), (std::vector{0.25 + 1}));  // on: u - off_point
  // At a located crossing u sits on the edge: the direction decides.
  h.set_mode("on", 0);
  h.set_input("u", 1.0 - 1e-16);
  h.set_crossing("switch", 1);
  h.update_modes(0);
  EXPECT_EQ(h.mode("on"), 1);
}

TEST(Relay, RejectsAnInvertedBand) {
  EXPECT_TRUE(test_support::rejects_param("Relay", {{"on_point", "0"}, {"off_point", "1"}}, "off_point",
                                          "above 'on_point'"));
}

}  // namespace
}  // namespace blocksim::blocks
