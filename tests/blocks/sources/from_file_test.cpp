#include "blocks/sources/from_file.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "framework/studies/runner.h"
#include "framework/testing/block_harness.h"
#include "tests/blocks/rejects_param.h"

namespace blocksim::blocks {
namespace from_file_test {

namespace fs = std::filesystem;

class FromFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder of its own: ctest runs this fixture's tests in parallel processes.
    std::string pattern = (fs::temp_directory_path() / "blocksim_from_file_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
    // a ramps 0 -> 2 over [0, 1], then jumps to 5 at t = 2 (time written twice).
    std::ofstream(dir_ / "rec.csv") << "time,a,b\n0,0,10\n1,2,20\n2,2,20\n2,5,20\n3,5,40\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file() const { return (dir_ / "rec.csv").string(); }
  double at(testing::BlockHarness& h, double t, int i = 0) {
    h.compute_outputs(t);
    return h.output("y", i);
  }
  fs::path dir_;
};

TEST_F(FromFileTest, InterpolatesLinearlyAndJumpsWhereATimeRepeats) {
  testing::BlockHarness h("FromFile", {{"file", file()}});
  EXPECT_DOUBLE_EQ(at(h, 0.25, 0), 0.5);
  EXPECT_DOUBLE_EQ(at(h, 0.25, 1), 12.5);
  EXPECT_DOUBLE_EQ(at(h, 1.999, 0), 2.0);
  EXPECT_DOUBLE_EQ(at(h, 2.0, 0), 5.0);  // from the jump on, the later sample
  EXPECT_DOUBLE_EQ(at(h, 2.5, 1), 30.0);
  EXPECT_DOUBLE_EQ(at(h, 9.0, 0), 5.0);  // held beyond the end
  // Stops where the slope changes or the value jumps: 1 (a's kink), 2 (the jump), and
  // the ends; not where nothing changes.
  EXPECT_EQ(h.discontinuities(0, 3), (std::vector<double>{0, 1, 2, 2, 3}));
}

TEST_F(FromFileTest, ColumnsByNameHoldAndExtrapolation) {
  testing::BlockHarness hold("FromFile", {{"file", file()}, {"columns", "b"}, {"interpolation", "hold"}});
  EXPECT_DOUBLE_EQ(at(hold, 0.9), 10.0);
  EXPECT_EQ(hold.output_vec("y").size(), 1u);
  testing::BlockHarness lin("FromFile", {{"file", file()}, {"columns", "b, a"}, {"extrapolation", "linear"}});
  EXPECT_DOUBLE_EQ(at(lin, 4.0, 0), 60.0);   // b's last slope 20/s
  EXPECT_DOUBLE_EQ(at(lin, -1.0, 1), -2.0);  // a's first slope 2/s
  testing::BlockHarness zero("FromFile", {{"file", file()}, {"extrapolation", "zero"}});
  EXPECT_DOUBLE_EQ(at(zero, 3.5, 1), 0.0);
}

TEST_F(FromFileTest, NamesAMissingColumnAndABadCell) {
  EXPECT_TRUE(test_support::rejects_param("FromFile", {{"file", file()}, {"columns", "c"}}, "columns",
                                          "no column 'c'.*columns: time, a, b"));
  std::ofstream(dir_ / "bad.csv") << "time,a\n0,1\n1,x\n";
  EXPECT_TRUE(test_support::rejects_param("FromFile", {{"file", (dir_ / "bad.csv").string()}}, "file",
                                          "bad.csv:3: 'x' is not a number"));
  std::ofstream(dir_ / "back.csv") << "time,a\n0,1\n1,1\n0.5,2\n";
  EXPECT_TRUE(test_support::rejects_param("FromFile", {{"file", (dir_ / "back.csv").string()}}, "file",
                                          "comes before"));
}

// In a diagram the file is found relative to the diagram, wherever the run starts.
TEST_F(FromFileTest, PathIsRelativeToTheDiagramFile) {
  fs::create_directories(dir_ / "sub");
  std::ofstream(dir_ / "sub" / "d.xml") << R"(<diagram name="d">
  <block type="FromFile" name="rec" file="../rec.csv" columns="a"/>
  <log signal="rec" as="a"/>
  <simulation t_end="3" output_interval="0.1"/>
</diagram>)";
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());  // anywhere but the diagram's folder
  RunRequest r;
  r.diagram = (dir_ / "sub" / "d.xml").string();
  RunOutcome o = run_diagram(r);
  fs::current_path(cwd);
  ASSERT_FALSE(o.result.failure) << *o.result.failure;
  const std::vector<double> t = o.result.column("time"), a = o.result.column("a");
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] <= 1) {
      EXPECT_NEAR(a[i], 2 * t[i], 1e-12) << t[i];
    }
}

}  // namespace
}  // namespace blocksim::blocks
