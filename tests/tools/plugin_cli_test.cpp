// The plugin options of the `blocksim` command (--plugin, BLOCKSIM_PLUGIN_PATH,
// <plugin> in a diagram) and `blocksim new-block`, run as a user runs them, with the
// test block libraries of tests/plugins/.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "framework/version.h"
#include "tests/tools/cli_support.h"

namespace blocksim {
namespace plugin_cli_test {

namespace fs = std::filesystem;
using cli_testing::slurp;

const fs::path kPlugins = BLOCKSIM_TEST_PLUGIN_DIR;
const std::string kScale = fs::canonical(kPlugins / "search_path" / "libtest_scale_blocks.so").string();
const std::string kTwin = fs::canonical(kPlugins / "libtest_twin_blocks.so").string();
const std::string kOldAbi = fs::canonical(kPlugins / "libtest_old_abi_blocks.so").string();

class PluginCli : public cli_testing::CliTest {
 protected:
  void TearDown() override {
    ::unsetenv("BLOCKSIM_PLUGIN_PATH");
    CliTest::TearDown();
  }
  // Constant 1.5 through ScaleBy K = 4, its library named as `plugin_file`.
  void write_diagram(const fs::path& file, const std::string& plugin_file) const {
    std::ofstream(file) << "<diagram name=\"scaled\">\n  <plugin file=\"" << plugin_file << "\"/>\n"
                        << "  <block type=\"Constant\" name=\"c\" value=\"1.5\"/>\n"
                        << "  <block type=\"ScaleBy\" name=\"s\" K=\"4\"/>\n"
                        << "  <connect from=\"c\" to=\"s\"/>\n  <log signal=\"s\" as=\"y\"/>\n"
                        << "  <simulation t_end=\"0.002\"/>\n</diagram>\n";
  }
};

TEST_F(PluginCli, BlocksListsAPluginsTypesWithTheirLibrary) {
  const Result r = run({"blocks", "--plugin", kScale});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ScaleBy  [test_plugins, from " + kScale + "]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Gain  [math]"), std::string::npos);
}

TEST_F(PluginCli, TheSearchPathLoadsEveryLibraryInIt) {
  ::setenv("BLOCKSIM_PLUGIN_PATH", (kPlugins / "search_path").c_str(), 1);
  const Result r = run({"blocks"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ScaleBy  [test_plugins, from " + kScale + "]"), std::string::npos) << r.out;
}

TEST_F(PluginCli, ADiagramsPluginIsFoundBesideIt) {
  fs::copy_file(kScale, path("libtest_scale_blocks.so"));
  write_diagram(path("scaled.xml"), "libtest_scale_blocks.so");
  const Result r = run({"run", path("scaled.xml").string(), "--out", path("scaled.csv").string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(path("scaled.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time,y");
  EXPECT_NE(csv.find("\n0.001,6\n"), std::string::npos) << csv;
}

TEST_F(PluginCli, AMissingPluginIsBadInputAndWritesNothing) {
  write_diagram(path("scaled.xml"), "libnot_there.so");
  const Result r = run({"run", path("scaled.xml").string(), "--out", path("scaled.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(path("scaled.xml").string() + ":2: error: cannot load block library"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("scaled.csv")));
}

TEST_F(PluginCli, AnotherBlocksimsLibraryIsRefused) {
  const Result r = run({"check", "--plugin", kOldAbi, BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(kOldAbi + ": error: block library was built for 'blocksim 0.1;"),
            std::string::npos)
      << r.err;
}

TEST_F(PluginCli, ATypeDefinedTwiceNamesBothFiles) {
  const Result r = run({"blocks", "--plugin", kScale, "--plugin", kTwin});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'ScaleBy' is defined twice: by " + kScale + " and by " + kTwin), std::string::npos) << r.err;
}

TEST_F(PluginCli, VersionIsTheProjectsVersion) {
  const Result r = run({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "blocksim " BLOCKSIM_VERSION_STRING "\n");
}

TEST_F(PluginCli, NewBlockWritesTheSkeletonOnceAndChecksTheName) {
  const Result r = run({"new-block", "FirstOrderLag", "--dir", path("lag").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"first_order_lag.h", "first_order_lag.cpp", "first_order_lag_test.cpp", "CMakeLists.txt"})
    EXPECT_TRUE(fs::exists(path("lag") / f)) << f;
  EXPECT_NE(slurp(path("lag") / "first_order_lag.cpp").find("BLOCKSIM_REGISTER_BLOCK(first_order_lag::FirstOrderLag"),
            std::string::npos);
  const Result again = run({"new-block", "FirstOrderLag", "--dir", path("lag").string()});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("exists already"), std::string::npos) << again.err;
  EXPECT_EQ(run({"new-block", "first_order_lag", "--dir", path("x").string()}).code, 2);
  const Result builtin = run({"new-block", "Gain", "--dir", path("gain").string()});
  EXPECT_EQ(builtin.code, 2);
  EXPECT_NE(builtin.err.find("block type 'Gain' exists already"), std::string::npos) << builtin.err;
  EXPECT_FALSE(fs::exists(path("gain")));
}

}  // namespace
}  // namespace blocksim
