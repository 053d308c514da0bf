#include "blocks/tables/lookup_1d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/scratch_dir.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace lookup_1d_test {

using testing::BlockHarness;

double at(BlockHarness& h, double u) {
  h.set_input("u", u);
  h.compute_outputs(0);
  return h.output("y");
}

TEST(Lookup1D, LinearInterpolatesAndClipsOrExtrapolates) {
  BlockHarness clip("Lookup1D", {{"breakpoints", "0, 1, 3"}, {"table", "0, 2, 3"}});
  EXPECT_DOUBLE_EQ(at(clip, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(at(clip, 2.0), 2.5);
  EXPECT_DOUBLE_EQ(at(clip, -4.0), 0.0);
  EXPECT_DOUBLE_EQ(at(clip, 9.0), 3.0);
  BlockHarness ext("Lookup1D", {{"breakpoints", "0, 1, 3"}, {"table", "0, 2, 3"}, {"extrapolation", "extrapolate"}});
  EXPECT_DOUBLE_EQ(at(ext, -1.0), -2.0);  // first segment's slope 2
  EXPECT_DOUBLE_EQ(at(ext, 5.0), 4.0);    // last segment's slope 1/2
}

TEST(Lookup1D, NearestTakesTheClosestBreakpoint) {
  BlockHarness h("Lookup1D", {{"breakpoints", "0, 1, 3"}, {"table", "10, 20, 30"}, {"method", "nearest"}});
  EXPECT_DOUBLE_EQ(at(h, 0.4), 10.0);
  EXPECT_DOUBLE_EQ(at(h, 0.6), 20.0);
  EXPECT_DOUBLE_EQ(at(h, 1.9), 20.0);
  EXPECT_DOUBLE_EQ(at(h, 2.1), 30.0);
  EXPECT_DOUBLE_EQ(at(h, 50), 30.0);
}

// Natural spline through (0,0), (1,1), (2,0): M1 solves 4 M1 = 6 (-1 - 1), M1 = -3, so on
// [0, 1] s(t) = t + (-3)/6 (t^3 - t) = t + t (1 - t^2)/2 (the segment formula, h = 1).
TEST(Lookup1D, SplineIsTheNaturalCubic) {
  BlockHarness h("Lookup1D", {{"breakpoints", "0, 1, 2"}, {"table", "0, 1, 0"}, {"method", "spline"}});
  for (double t : {0.1, 0.5, 0.9}) EXPECT_NEAR(at(h, t), t + t * (1 - t * t) / 2, 1e-14) << t;
  EXPECT_NEAR(at(h, 1.5), at(h, 0.5), 1e-14);  // symmetric data, symmetric spline
  // C2 at the knot: one-sided second differences agree; zero second derivative at the end.
  const double d = 1e-4;
  const double left = (at(h, 1) - 2 * at(h, 1 - d) + at(h, 1 - 2 * d)) / (d * d);
  const double right = (at(h, 1 + 2 * d) - 2 * at(h, 1 + d) + at(h, 1)) / (d * d);
  EXPECT_NEAR(left, -3.0, 1e-3);
  EXPECT_NEAR(right, -3.0, 1e-3);
  EXPECT_NEAR((at(h, 2 * d) - 2 * at(h, d) + at(h, 0)) / (d * d), 0.0, 2e-3);
  EXPECT_DOUBLE_EQ(at(h, 7.0), 0.0);  // clipped
}

TEST(Lookup1D, SplineExtrapolatesAlongTheEndTangent) {
  BlockHarness h("Lookup1D",
                 {{"breakpoints", "0, 1, 2"}, {"table", "0, 1, 0"}, {"method", "spline"}, {"extrapolation", "extrapolate"}});
  // s'(0) = 1 + 1/2 = 3/2 from s(t) = t + t (1 - t^2)/2.
  EXPECT_NEAR(at(h, -2.0), -3.0, 1e-14);
  EXPECT_TRUE(h.block().zero_crossings_decl().empty());  // C2 everywhere: no surface
}

TEST(Lookup1D, KinksAreSurfacesAndTheModeHoldsTheSegment) {
  BlockHarness h("Lookup1D", {{"breakpoints", "0, 1, 3"}, {"table", "0, 2, 3"}});
  h.set_follow_modes(false);
  h.set_input("u", 0.5);
  h.update_modes(0);
  EXPECT_EQ(h.mode("region"), 1);  // regions: below 0, [0, 1], [1, 3], above 3
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{0.5, -0.5, -2.5}));
  // Past the kink at 1 before the crossing is located: still the first segment's formula.
  h.set_input("u", 1.5);
  h.compute_outputs(0);
  EXPECT_DOUBLE_EQ(h.output("y"), 3.0);
  h.set_input("u", 1.0);
  h.set_crossing("kink", 1, 1);
  h.update_modes(0);
  h.update_modes(0);  // idempotent
  EXPECT_EQ(h.mode("region"), 2);
  h.clear_crossings();
  // An input that jumps across several kinks at once lands in the right region.
  h.set_input("u", -2);
  h.update_modes(0);
  EXPECT_EQ(h.mode("region"), 0);
}

TEST(Lookup1D, PartialsAreTheSegmentSlope) {
  for (const char* method : {"linear", "spline"}) {
    BlockHarness h("Lookup1D", {{"breakpoints", "0, 1, 3, 4"}, {"table", "0, 2, 3, -1"}, {"method", method}});
    for (double u : {0.3, 1.7, 3.2, -1.0, 5.0}) {
      h.set_input("u", u);
      EXPECT_TRUE(testing::partials_mismatches(h, 0).empty()) << method << " at " << u;
    }
  }
}

TEST(Lookup1D, ReadsItsTableFromACsvFileByColumnName) {
  const testing::ScratchDir dir("blocksim_lookup1d");
  const auto path = dir.write("valve.csv", "# valve characteristic\nvoltage,flow,other\n0,0,9\n5,1e-3,9\n10,4e-3,9\n");
  BlockHarness h("Lookup1D", {{"file", path.string()}, {"x_column", "voltage"}, {"y_column", "flow"}});
  EXPECT_DOUBLE_EQ(at(h, 7.5), 2.5e-3);
  EXPECT_TRUE(test_support::rejects_param("Lookup1D", {{"file", path.string()}, {"y_column", "flwo"}}, "y_column",
                                          "no column 'flwo'.*did you mean 'flow'"));
  std::filesystem::remove(path);
  EXPECT_TRUE(test_support::rejects_param("Lookup1D", {{"file", path.string()}}, "file", "cannot open"));
}

TEST(Lookup1D, RejectsBadTables) {
  EXPECT_TRUE(test_support::rejects_param("Lookup1D", {{"breakpoints", "0, 2, 1"}, {"table", "1, 2, 3"}},
                                          "breakpoints", "strictly increasing: element 3"));
  EXPECT_TRUE(test_support::rejects_param("Lookup1D", {{"breakpoints", "0, 1"}, {"table", "1, 2, 3"}}, "table",
                                          "3 values for 2 breakpoints"));
  EXPECT_TRUE(test_support::rejects_param("Lookup1D", {{"breakpoints", "0"}, {"table", "1"}}, "breakpoints",
                                          "at least 2"));
  EXPECT_TRUE(test_support::rejects_param("Lookup1D", {{"method", "cubic"}}, "method", "one of|linear"));
}

}  // namespace
}  // namespace blocksim::blocks
