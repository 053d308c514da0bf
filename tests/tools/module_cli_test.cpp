// The optional back-ends as modules (framework/module.h) through the `blocksim`
// command: the command itself maps none of their libraries; a module that cannot be
// loaded (missing, not a shared object, another module under its name) is exit 4
// naming the module's file and the command, with nothing written; and a CSV run needs
// no module at all. BLOCKSIM_MODULE_DIR points the command at a folder of the test's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "cli_support.h"

namespace blocksim {
namespace module_cli_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kModuleCliCascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";
const std::string kModuleCliLag = BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml";
const fs::path kBuiltModules = BLOCKSIM_BINARY_DIR "/lib/blocksim";

class ModuleCli : public cli_testing::CliTest {
 protected:
  // A module folder of the test's own, empty until a test puts something in it.
  fs::path module_dir() const {
    fs::create_directories(path("modules"));
    return path("modules");
  }
  Result run_with_modules(const std::vector<std::string>& args) const {
    return run(args, "BLOCKSIM_MODULE_DIR=" + cli_testing::quote(module_dir().string()) + " ");
  }
  // Nothing but the module folder (and no temporary file of an output) is left.
  std::vector<std::string> files_left() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_))
      if (entry.path().filename() != "modules") names.push_back(entry.path().filename().string());
    return names;
  }
};

std::string module_cli_ldd(const std::string& file) {
  std::string text;
  FILE* pipe = ::popen(("ldd " + cli_testing::quote(file)).c_str(), "r");
  if (!pipe) return text;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
  ::pclose(pipe);
  return text;
}

TEST_F(ModuleCli, TheCommandLinksNoneOfTheBackEndsLibraries) {
  const std::string libraries = module_cli_ldd(cli_testing::kBinary);
  ASSERT_THAT(libraries, HasSubstr("libblocksim_api"));  // ldd worked
  for (const char* heavy : {"libhdf5", "libmatio", "libgvc", "libceres", "libmpi", "libcpp-httplib", "libssl", "libcurl"})
    EXPECT_THAT(libraries, Not(HasSubstr(heavy))) << heavy;
  for (const char* module : {"hdf5", "mat", "graphviz", "ceres", "serve"})
    EXPECT_TRUE(fs::exists(kBuiltModules / ("blocksim_" + std::string(module) + ".so"))) << module;
}

TEST_F(ModuleCli, ACsvRunNeedsNoModule) {
  Result r = run_with_modules({"run", kModuleCliLag, "--out", path("lag.csv").string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("lag.csv")));
}

TEST_F(ModuleCli, AMissingHdf5ModuleIsExit4NamingItsFileAndTheCommand) {
  Result r = run_with_modules({"run", kModuleCliLag, "--out", path("lag.h5").string(), "--quiet"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("blocksim run: cannot load blocksim's hdf5 module " +
                               (module_dir() / "blocksim_hdf5.so").string() + " (needed for writing HDF5 files"));
  EXPECT_THAT(r.err, HasSubstr("No such file"));  // the dynamic loader's reason
  EXPECT_TRUE(files_left().empty()) << files_left().front();
}

TEST_F(ModuleCli, AFileThatIsNotASharedObjectIsExit4WithTheLoadersReason) {
  // Longer than an ELF header, so the loader reads it and rejects it for what it is.
  { std::ofstream(module_dir() / "blocksim_mat.so") << std::string(256, 'x'); }
  Result r = run_with_modules({"run", kModuleCliLag, "--out", path("lag.mat").string(), "--quiet"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("blocksim run: cannot load blocksim's mat module " +
                               (module_dir() / "blocksim_mat.so").string()));
  EXPECT_THAT(r.err, HasSubstr("invalid ELF header"));
  EXPECT_TRUE(files_left().empty()) << files_left().front();
}

TEST_F(ModuleCli, AnotherModuleUnderItsNameIsExit4) {
  fs::copy_file(kBuiltModules / "blocksim_graphviz.so", module_dir() / "blocksim_hdf5.so");
  Result r = run_with_modules({"run", kModuleCliLag, "--out", path("lag.h5").string(), "--quiet"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("blocksim run: cannot use blocksim's hdf5 module " +
                               (module_dir() / "blocksim_hdf5.so").string()));
  EXPECT_THAT(r.err, HasSubstr("it is not the hdf5 module (no blocksim_module_hdf5)"));
}

TEST_F(ModuleCli, DrawAndServeNameTheirCommand) {
  Result draw = run_with_modules({"draw", kModuleCliCascade, "-o", path("c.svg").string()});
  EXPECT_EQ(draw.code, 4) << draw.err;
  EXPECT_THAT(draw.err, HasSubstr("blocksim draw: cannot load blocksim's graphviz module " +
                                  (module_dir() / "blocksim_graphviz.so").string()));
  EXPECT_FALSE(fs::exists(path("c.svg")));
  // DOT text needs no Graphviz.
  EXPECT_EQ(run_with_modules({"draw", kModuleCliCascade, "-o", path("c.dot").string()}).code, 0);

  Result serve = run_with_modules({"serve", dir_.string()});
  EXPECT_EQ(serve.code, 4) << serve.err;
  EXPECT_THAT(serve.err, HasSubstr("blocksim serve: cannot load blocksim's serve module " +
                                   (module_dir() / "blocksim_serve.so").string()));
}

TEST_F(ModuleCli, WithTheBuiltModulesEachFormatIsWritten) {
  for (const char* name : {"lag.h5", "lag.mat"}) {
    Result r = run({"run", kModuleCliLag, "--out", path(name).string(), "--quiet"});
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    EXPECT_GT(fs::file_size(path(name)), 0u) << name;
  }
  ASSERT_EQ(run({"draw", kModuleCliLag, "-o", path("lag.svg").string()}).code, 0);
  EXPECT_THAT(cli_testing::slurp(path("lag.svg")), HasSubstr("<svg"));
}

}  // namespace
}  // namespace blocksim
