// framework/module.h in the process: where modules are looked for, one table per
// module however often it is asked for, and what a module that cannot be used says.
// (tests/tools/module_cli_test.cpp goes through the command.)
#include "framework/module.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "framework/io/graphviz_render.h"

namespace blocksim {
namespace module_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Sets BLOCKSIM_MODULE_DIR for one test, putting back what was there.
class ModuleDirOverride {
 public:
  explicit ModuleDirOverride(const std::string& dir) {
    if (const char* old = std::getenv(kModuleDirVariable)) previous_ = old, had_ = true;
    ::setenv(kModuleDirVariable, dir.c_str(), 1);
  }
  ~ModuleDirOverride() {
    if (had_) ::setenv(kModuleDirVariable, previous_.c_str(), 1);
    else ::unsetenv(kModuleDirVariable);
  }

 private:
  std::string previous_;
  bool had_ = false;
};

TEST(ModuleDirectory, IsBlocksimNextToTheApiLibraryUnlessTheVariableSaysOtherwise) {
  {
    ModuleDirOverride unset("");  // an empty value counts as unset
    EXPECT_EQ(fs::weakly_canonical(module_directory()), fs::weakly_canonical(BLOCKSIM_BINARY_DIR "/lib/blocksim"));
  }
  ModuleDirOverride elsewhere("/some/where");
  EXPECT_EQ(module_directory(), "/some/where");
  EXPECT_EQ(module_file("hdf5"), "/some/where/blocksim_hdf5.so");
}

TEST(LoadModule, GivesTheSameTableEveryTimeAndItWorks) {
  const auto& first = load_module<GraphvizModule>("graphviz", "this test");
  const auto& again = load_module<GraphvizModule>("graphviz", "this test");
  EXPECT_EQ(&first, &again);
  const std::string svg = first.render("digraph { a -> b }", "svg", "dot");
  EXPECT_THAT(svg, HasSubstr("<svg"));
}

TEST(LoadModule, AMissingModuleIsModuleUnavailableNamingItsFileAndPurpose) {
  ModuleDirOverride nowhere("/nonexistent/blocksim-modules");
  try {
    load_module_table("mat", "reading what this test asks for");
    FAIL() << "no exception";
  } catch (const ModuleUnavailable& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("cannot load blocksim's mat module /nonexistent/blocksim-modules/blocksim_mat.so"));
    EXPECT_THAT(what, HasSubstr("(needed for reading what this test asks for)"));
    const IoError& as_io = e;  // exit 4 wherever IoError is mapped
    EXPECT_EQ(std::string(as_io.what()), what);
  }
}

}  // namespace
}  // namespace blocksim
