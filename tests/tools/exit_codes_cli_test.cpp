// Each exit code of README "Exit codes" through the real `blocksim` binary: 0 ok,
// 2 bad input, 3 solver failure, 4 an I/O or external-tool failure (a folder that
// cannot be created, a write that fails part-way as on a full disk, gnuplot missing
// or failing), and that a failed output leaves no file behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.h"

namespace blocksim {
namespace exit_codes_cli_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kLag = BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml";

class ExitCodes : public cli_testing::CliTest {
 protected:
  fs::path write(const std::string& name, const std::string& text, bool executable = false) const {
    fs::path p = dir_ / name;
    std::ofstream(p) << text;
    if (executable) fs::permissions(p, fs::perms::owner_all);
    return p;
  }
};

TEST_F(ExitCodes, ASuccessfulRunExits0) {
  Result r = run({"run", kLag, "--out", path("lag.csv").string(), "--quiet"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::exists(path("lag.csv")));
}

TEST_F(ExitCodes, BadInputExits2) {
  Result r = run({"run", kLag, "--set", "nope=1", "--out", path("lag.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("error: --set nope: "));
  r = run({"run", kLag, "--solver", "euler", "--out", path("lag.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--solver"));
  EXPECT_FALSE(fs::exists(path("lag.csv")));
}

TEST_F(ExitCodes, ASolverFailureExits3) {
  const fs::path f = write("nan.xml", cli_testing::kNanDiagram);
  Result r = run({"run", f.string(), "--out", path("nan.csv").string()});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error: solver failed at t = 0.05"));
}

TEST_F(ExitCodes, AnOutputFolderThatCannotBeCreatedExits4) {
  write("file", "a regular file, so no folder can be made below it\n");
  Result r = run({"run", kLag, "--out", path("file/lag.csv").string(), "--quiet"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_THAT(r.err, StartsWith("error: cannot write '" + path("file/lag.csv").string() + "'"));
}

// A file-size limit makes writes fail part-way, as a full disk does: the CSV is
// complete or absent, never half-written under its name.
TEST_F(ExitCodes, AWriteThatFailsPartWayExits4AndLeavesNoFile) {
  Result r = run({"run", kLag, "--out", path("lag.csv").string(), "--quiet"}, "trap '' XFSZ; ulimit -f 1; ");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error while writing '" + path("lag.csv").string() + "'"));
  EXPECT_FALSE(fs::exists(path("lag.csv")));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr(".tmp"))) << "temporary file left behind";
}

TEST_F(ExitCodes, MissingGnuplotExits4) {
  fs::create_directories(path("empty-bin"));
  Result r = run({"run", kLag, "--out", path("lag.csv").string(), "--plot", path("lag.png").string(), "--quiet"},
                 "PATH=" + cli_testing::quote(path("empty-bin").string()) + " ");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("plot: cannot run 'gnuplot'"));
  EXPECT_FALSE(fs::exists(path("lag.png")));
}

TEST_F(ExitCodes, FailingGnuplotExits4) {
  fs::create_directories(path("bin"));
  write("bin/gnuplot", "#!/bin/sh\necho 'gnuplot: broken' >&2\nexit 1\n", /*executable=*/true);
  Result r = run({"run", kLag, "--out", path("lag.csv").string(), "--plot", path("lag.png").string(), "--quiet"},
                 "PATH=" + cli_testing::quote(path("bin").string()) + ":/usr/bin:/bin ");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("plot: gnuplot failed (exit 1)"));
  EXPECT_THAT(r.err, HasSubstr("gnuplot: broken"));
  EXPECT_FALSE(fs::exists(path("lag.png")));
}

}  // namespace
}  // namespace blocksim
