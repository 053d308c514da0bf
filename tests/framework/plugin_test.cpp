// Block libraries loaded at run time (framework/plugin.h), with the test libraries of
// tests/plugins/: loading and using one, and every refusal (missing file, another
// blocksim's ABI tag, a type defined twice), each leaving the registry unchanged.
// Loaded libraries stay loaded, so each test holds whatever order the tests run in.
#include "framework/plugin.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "framework/error.h"
#include "framework/loader/xml_loader.h"
#include "framework/registry.h"
#include "framework/studies/runner.h"
#include "framework/testing/block_harness.h"

namespace blocksim {
namespace plugin_test {

namespace fs = std::filesystem;

const fs::path kPlugins = BLOCKSIM_TEST_PLUGIN_DIR;
const std::string kScale = (kPlugins / "search_path" / "libtest_scale_blocks.so").string();
const std::string kTwin = (kPlugins / "libtest_twin_blocks.so").string();
const std::string kGain = (kPlugins / "libtest_gain_blocks.so").string();
const std::string kOldAbi = (kPlugins / "libtest_old_abi_blocks.so").string();

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Plugin, ItsBlocksRegisterWithTheirSourceAndRun) {
  const LoadedPlugin& loaded = load_plugin(kScale);
  EXPECT_EQ(loaded.block_types, std::vector<std::string>{"ScaleBy"});
  const BlockType* type = Registry::instance().find("ScaleBy");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->library, "test_plugins");
  EXPECT_EQ(type->source, fs::canonical(kScale).string());
  testing::BlockHarness h("ScaleBy", {{"K", "3"}});
  h.set_input("u", 2.0);
  h.compute_outputs(0.0);
  EXPECT_DOUBLE_EQ(h.output("y"), 6.0);
  // A second load of the same file (another spelling of its path) is a no-op.
  const size_t count = loaded_plugins().size();
  EXPECT_EQ(&load_plugin((kPlugins / "search_path" / "." / "libtest_scale_blocks.so").string()), &loaded);
  EXPECT_EQ(loaded_plugins().size(), count);
}

TEST(Plugin, AMissingFileNamesItWithTheLoadersMessage) {
  const std::string missing = (kPlugins / "libno_such_blocks.so").string();
  const std::string text = message_of([&] { load_plugin(missing); });
  EXPECT_NE(text.find(missing + ": error: cannot load block library"), std::string::npos) << text;
  EXPECT_NE(text.find("No such file or directory"), std::string::npos) << text;
}

TEST(Plugin, ASharedLibraryThatIsNoBlockLibraryIsRefused) {
  const std::string api = fs::canonical(kPlugins / ".." / ".." / "lib" / "libblocksim_api.so").string();
  const std::string text = message_of([&] { load_plugin(api); });
  EXPECT_NE(text.find(api + ": error: not a blocksim block library (it has no blocksim_plugin_abi_tag"), std::string::npos)
      << text;
}

TEST(Plugin, AnotherBlocksimsLibraryIsRefusedBeforeItRegistersAnything) {
  const size_t count = loaded_plugins().size();
  const std::string text = message_of([&] { load_plugin(kOldAbi); });
  EXPECT_NE(text.find("was built for 'blocksim 0.1;"), std::string::npos) << text;
  EXPECT_NE(text.find("this blocksim is '" + plugin_abi_tag() + "'"), std::string::npos) << text;
  EXPECT_EQ(Registry::instance().find("ScaleByOld"), nullptr);
  EXPECT_EQ(loaded_plugins().size(), count);
}

TEST(Plugin, ATypeDefinedTwiceNamesBothLibraries) {
  load_plugin(kScale);
  const std::string text = message_of([&] { load_plugin(kTwin); });
  EXPECT_NE(text.find("block type 'ScaleBy' is defined twice: by " + fs::canonical(kScale).string() + " and by " +
                      fs::canonical(kTwin).string()),
            std::string::npos)
      << text;
  EXPECT_EQ(Registry::instance().find("ScaleBy")->source, fs::canonical(kScale).string());
}

TEST(Plugin, ABuiltInTypeNameIsRefused) {
  const std::string text = message_of([&] { load_plugin(kGain); });
  EXPECT_NE(text.find("block type 'Gain' is defined twice: built in (library 'math') and by " +
                      fs::canonical(kGain).string()),
            std::string::npos)
      << text;
  EXPECT_TRUE(Registry::instance().find("Gain")->source.empty());
}

// A diagram next to its block library: <plugin file> is relative to the diagram.
std::string scale_diagram(const std::string& plugin_file) {
  return "<diagram name=\"scaled\">\n"
         "  <plugin file=\"" + plugin_file + "\"/>\n"
         "  <block type=\"Constant\" name=\"c\" value=\"1.5\"/>\n"
         "  <block type=\"ScaleBy\" name=\"s\" K=\"4\"/>\n"
         "  <connect from=\"c\" to=\"s\"/>\n"
         "  <log signal=\"s\" as=\"y\"/>\n"
         "  <simulation t_end=\"0.01\"/>\n"
         "</diagram>\n";
}

TEST(Plugin, APluginElementIsRelativeToItsDiagram) {
  RunRequest request;
  request.diagram = (kPlugins / "search_path" / "scaled.xml").string();
  request.text = scale_diagram("libtest_scale_blocks.so");
  RunOutcome outcome = run_diagram(request);
  for (double y : outcome.result.column("y")) EXPECT_DOUBLE_EQ(y, 6.0);
}

TEST(Plugin, APluginElementThatCannotLoadNamesTheDiagramLine) {
  const std::string diagram = (kPlugins / "scaled.xml").string();  // no libtest_scale_blocks.so beside it
  const std::string text =
      message_of([&] { load_diagram_text(scale_diagram("libtest_scale_blocks.so"), diagram); });
  EXPECT_NE(text.find(diagram + ":2: error: cannot load block library"), std::string::npos) << text;
}

TEST(Plugin, TheSearchPathLoadsItsLibrariesAndFindsBareNames) {
  ::setenv(kPluginPathVariable, (kPlugins / "search_path").c_str(), 1);
  EXPECT_EQ(resolve_plugin_file("libtest_scale_blocks.so", "/nonexistent"), kScale);
  load_plugins_from_search_path();
  ASSERT_NE(Registry::instance().find("ScaleBy"), nullptr);
  ::setenv(kPluginPathVariable, (kPlugins / "no_such_dir").c_str(), 1);
  EXPECT_NE(message_of(load_plugins_from_search_path).find("BLOCKSIM_PLUGIN_PATH: '"), std::string::npos);
  ::unsetenv(kPluginPathVariable);
}

}  // namespace
}  // namespace blocksim
