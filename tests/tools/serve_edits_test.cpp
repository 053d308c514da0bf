// The editor's edits beyond a diagram's top level (tools/serve/): blank lines kept
// through edits, <log>s and <simulation> edited in place, a subsystem type's inside
// edited in the library that defines it and validated as it will be saved.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/error.h"
#include "tests/scratch_dir.h"
#include "tools/serve/diagram_edits.h"
#include "tools/serve/edit_session.h"
#include "tools/serve/served_tree.h"
#include "tools/serve/source_file.h"
#include "tools/serve/validation.h"

namespace blocksim::serve {
namespace serve_edits_test {

namespace fs = std::filesystem;

constexpr const char* kLibrary = R"(<?xml version="1.0"?>
<library name="l">
  <!-- twice its input -->
  <define name="Twice">
    <inport name="u"/>
    <block type="Gain" name="g" K="2"/>
    <connect from="u" to="g"/>
    <outport name="y" from="g"/>
  </define>
</library>
)";

constexpr const char* kDiagram = R"(<?xml version="1.0"?>
<diagram name="d">
  <include file="lib.xml"/>
  <block type="Constant" name="c" value="3"/>
  <subsystem type="Twice" name="t"/>
  <connect from="c" to="t.u"/>

  <log signal="c" as="c"/>
  <log signal="t.y" as="y"/>

  <simulation t_end="1" output_interval="0.5"/>
</diagram>
)";

class ServeEdits : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_.write("lib.xml", kLibrary);
    file_ = scratch_.write("d.xml", kDiagram);
  }
  std::unique_ptr<EditSession> open() {
    std::string error;
    auto session = EditSession::open(fs::canonical(file_), tree_, error);
    EXPECT_TRUE(session) << error;
    return session;
  }
  testing::ScratchDir scratch_{"blocksim_serve_edits"};
  fs::path file_;
  ServedTree tree_{scratch_.path()};
};

TEST_F(ServeEdits, ABlankLineStaysBeforeTheElementItPreceded) {
  auto session = open();
  EXPECT_EQ(session->diagram().text(), kDiagram);
  // The first log goes: the blank line before it goes with it, the others stay.
  session->apply({{"logs", {{{"signal", "t.y"}, {"as", "y"}}}}});
  const std::string text = session->diagram().text();
  EXPECT_NE(text.find("<connect from=\"c\" to=\"t.u\"/>\n  <log signal=\"t.y\" as=\"y\"/>\n\n  <simulation"),
            std::string::npos)
      << text;
}

TEST_F(ServeEdits, LogsAreReorderedAddedAndRemovedInPlace) {
  auto session = open();
  session->apply({{"logs", {{{"signal", "t.y"}, {"as", "y"}, {"unit", "m"}},
                            {{"signal", "c"}, {"as", "c"}},
                            {{"signal", "c"}, {"as", "c2"}}}}});
  const std::string text = session->diagram().text();
  std::string lines;  // without the blank lines, which stay with the elements they preceded
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines += line + "\n";
  EXPECT_NE(lines.find("<connect from=\"c\" to=\"t.u\"/>\n  <log signal=\"t.y\" as=\"y\" unit=\"m\"/>\n"
                       "  <log signal=\"c\" as=\"c\"/>\n  <log signal=\"c\" as=\"c2\"/>\n  <simulation"),
            std::string::npos)
      << text;
  EXPECT_TRUE(validate_text(text, file_)["ok"]) << validate_text(text, file_).dump();
}

TEST_F(ServeEdits, SimulationSettingsAreSetAndRemoved) {
  auto session = open();
  session->apply({{"simulation", {{"t_end", "2"}, {"solver", "rk4"}}}});
  const std::string text = session->diagram().text();
  EXPECT_NE(text.find("<simulation t_end=\"2\" solver=\"rk4\"/>"), std::string::npos) << text;
  // None left: the element stays, empty (the defaults apply).
  auto again = open();
  again->apply({{"simulation", nlohmann::json::object()}});
  EXPECT_NE(again->diagram().text().find("\n\n  <simulation/>\n</diagram>"), std::string::npos) << again->diagram().text();
}

TEST_F(ServeEdits, AnEditInsideATypeChangesItsLibraryOnly) {
  auto session = open();
  session->apply({{"defines", {{{"name", "Twice"},
                                {"blocks", {{{"name", "g"}, {"type", "Gain"}, {"kind", "block"}, {"params", {{"K", "3"}}}}}},
                                {"outports", {{{"name", "y"}, {"from", "g"}}, {{"name", "u_copy"}, {"from", "u"}}}}}}}});
  EXPECT_EQ(session->diagram().text(), kDiagram);
  const auto changed = session->changed_libraries();
  ASSERT_EQ(changed.size(), 1u);
  const std::string lib = changed[0]->text();
  EXPECT_NE(lib.find("  <!-- twice its input -->\n  <define name=\"Twice\">"), std::string::npos) << lib;
  EXPECT_NE(lib.find("<block type=\"Gain\" name=\"g\" K=\"3\"/>"), std::string::npos) << lib;
  EXPECT_NE(lib.find("<outport name=\"y\" from=\"g\"/>\n    <outport name=\"u_copy\" from=\"u\"/>\n  </define>"),
            std::string::npos)
      << lib;
  // Validated with the library as it will be saved, not as it is on the disk.
  EXPECT_TRUE(validate_text(session->diagram().text(), file_, session->changed_texts())["ok"]);
  session->apply({{"defines", {{{"name", "Twice"},
                                {"blocks", {{{"name", "g"}, {"type", "Gain"}, {"kind", "block"}, {"params", {{"K", "oops"}}}}}}}}}});
  const nlohmann::json verdict = validate_text(session->diagram().text(), file_, session->changed_texts());
  ASSERT_FALSE(verdict["ok"]);
  EXPECT_EQ(verdict["errors"][0]["define"], "Twice");
  EXPECT_EQ(verdict["errors"][0]["name"], "g");
  EXPECT_EQ(verdict["errors"][0]["line"], 6);
  EXPECT_TRUE(validate_text(session->diagram().text(), file_)["ok"]);  // the disk's library is untouched
}

TEST_F(ServeEdits, ANewTypeGoesIntoTheDiagramAfterItsIncludes) {
  auto session = open();
  session->apply({{"defines", {{{"name", "Thrice"},
                                {"inports", {{{"name", "u"}}}},
                                {"blocks", {{{"name", "g"}, {"type", "Gain"}, {"kind", "block"}, {"params", {{"K", "3"}}}}}},
                                {"wires", {{{"from", "u"}, {"to", {"g"}}}}},
                                {"outports", {{{"name", "y"}, {"from", "g"}}}}}}},
                  {"blocks", {{{"name", "c"}, {"type", "Constant"}, {"kind", "block"}, {"params", {{"value", "3"}}}},
                              {{"name", "t"}, {"type", "Thrice"}, {"kind", "subsystem"}, {"params", nlohmann::json::object()}}}}});
  const std::string text = session->diagram().text();
  EXPECT_NE(text.find("<include file=\"lib.xml\"/>\n  <define name=\"Thrice\">\n    <inport name=\"u\"/>\n"
                      "    <block type=\"Gain\" name=\"g\" K=\"3\"/>\n    <connect from=\"u\" to=\"g\"/>\n"
                      "    <outport name=\"y\" from=\"g\"/>\n  </define>\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("<subsystem type=\"Thrice\" name=\"t\"/>"), std::string::npos) << text;
  EXPECT_TRUE(validate_text(text, file_)["ok"]) << validate_text(text, file_).dump();
  EXPECT_TRUE(session->changed_libraries().empty());
}

TEST_F(ServeEdits, MalformedTypeEditsAreInputErrors) {
  for (const char* bad : {R"({"defines": {}})", R"({"defines": [{"name": "1x"}]})", R"({"defines": [{"name": "Gain"}]})",
                          R"({"defines": [{"name": "Twice", "outports": [{"from": "g"}]}]})",
                          R"({"defines": [{"name": "Twice", "rename": ""}]})", R"({"logs": [{"signal": 1}]})",
                          R"({"simulation": {"a-b": "1"}})"}) {
    auto session = open();
    EXPECT_THROW(session->apply(nlohmann::json::parse(bad)), InputError) << bad;
  }
}

}  // namespace
}  // namespace blocksim::serve
