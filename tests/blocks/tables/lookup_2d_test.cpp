#include "blocks/tables/lookup_2d.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/testing/block_harness.h"
#include "framework/testing/partials_check.h"
#include "tests/scratch_dir.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace lookup_2d_test {

using testing::BlockHarness;

double at(BlockHarness& h, double u1, double u2) {
  h.set_input("u1", u1);
  h.set_input("u2", u2);
  h.compute_outputs(0);
  return h.output("y");
}

// Bilinear interpolation reproduces any f = a + b x + c y + d x y exactly.
TEST(Lookup2D, BilinearReproducesABilinearFunction) {
  auto f = [](double x, double y) { return 1 + 2 * x + 3 * y + 4 * x * y; };
  const std::vector<double> x{0, 1, 3}, y{-1, 2};
  std::string table;
  for (double xi : x)
    for (double yj : y) table += (table.empty() ? "" : ", ") + std::to_string(f(xi, yj));
  BlockHarness h("Lookup2D", {{"breakpoints1", "0, 1, 3"}, {"breakpoints2", "-1, 2"}, {"table", table},
                              {"extrapolation", "extrapolate"}});
  for (auto [u1, u2] : {std::pair{0.5, 0.0}, {2.0, 1.5}, {2.9, -0.9}, {4.0, 3.0}})
    EXPECT_NEAR(at(h, u1, u2), f(u1, u2), 1e-12) << u1 << ", " << u2;
  EXPECT_TRUE(testing::partials_mismatches(h, 0).empty());
}

TEST(Lookup2D, ClipsEachAxisAndTakesTheNearest) {
  BlockHarness h("Lookup2D", {{"breakpoints1", "0, 1"}, {"breakpoints2", "0, 1"}, {"table", "0, 1, 2, 3"}});
  EXPECT_DOUBLE_EQ(at(h, -5, 0.5), 0.5);  // u1 clipped to 0: between z00 = 0 and z01 = 1
  EXPECT_DOUBLE_EQ(at(h, 9, 9), 3.0);
  BlockHarness n("Lookup2D", {{"breakpoints1", "0, 1"}, {"breakpoints2", "0, 1"}, {"table", "0, 1, 2, 3"},
                              {"method", "nearest"}});
  EXPECT_DOUBLE_EQ(at(n, 0.6, 0.4), 2.0);
}

// A separable table z_ij = g(x_i) h(y_j) gives the product of the two 1-D natural
// splines: checked against Lookup1D, an independent path through the same data.
TEST(Lookup2D, SplineOfASeparableTableIsTheProductOfOneDimensionalSplines) {
  const std::vector<double> x{0, 1, 2.5, 3}, g{1, 3, 2, 5}, y{0, 2, 3}, hy{2, -1, 4};
  std::string table;
  for (double gi : g)
    for (double hj : hy) table += (table.empty() ? "" : ", ") + std::to_string(gi * hj);
  BlockHarness s("Lookup2D", {{"breakpoints1", "0, 1, 2.5, 3"}, {"breakpoints2", "0, 2, 3"}, {"table", table},
                              {"method", "spline"}});
  BlockHarness sx("Lookup1D", {{"breakpoints", "0, 1, 2.5, 3"}, {"table", "1, 3, 2, 5"}, {"method", "spline"}});
  BlockHarness sy("Lookup1D", {{"breakpoints", "0, 2, 3"}, {"table", "2, -1, 4"}, {"method", "spline"}});
  for (auto [u1, u2] : {std::pair{0.3, 0.7}, {1.7, 2.5}, {2.8, 1.1}}) {
    sx.set_input("u", u1);
    sy.set_input("u", u2);
    sx.compute_outputs(0);
    sy.compute_outputs(0);
    EXPECT_NEAR(at(s, u1, u2), sx.output("y") * sy.output("y"), 1e-12);
    EXPECT_TRUE(testing::partials_mismatches(s, 0).empty()) << u1 << ", " << u2;
  }
}

TEST(Lookup2D, ReadsAMatrixCsv) {
  const testing::ScratchDir dir("blocksim_lookup2d");
  const auto path = dir.write("table.csv", "u1\\u2,0,10\n0,0,1\n2,2,3\n");
  BlockHarness h("Lookup2D", {{"file", path.string()}});
  EXPECT_DOUBLE_EQ(at(h, 1, 5), 1.5);
}

TEST(Lookup2D, RejectsATableOfTheWrongSize) {
  EXPECT_TRUE(test_support::rejects_param("Lookup2D", {{"table", "1, 2, 3"}}, "table", "2 x 2 breakpoints need 4"));
}

}  // namespace
}  // namespace blocksim::blocks
