// The units of `blocksim serve` (tools/serve/) alone: the served folder's bounds,
// the edits applied to a file's DOM, the loader's verdict mapped to the block, the
// run channel's events, the palette. The server as a process: tests/serve.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/error.h"
#include "framework/loader/xml_loader.h"
#include "framework/studies/runner.h"
#include "tools/serve/diagram_edits.h"
#include "tools/serve/source_file.h"
#include "tools/serve/diagram_view.h"
#include "tools/serve/palette.h"
#include "tools/serve/run_channel.h"
#include "tools/serve/served_tree.h"
#include "tools/serve/validation.h"
#include "tests/scratch_dir.h"

namespace blocksim::serve {
namespace serve_units_test {

namespace fs = std::filesystem;
const fs::path kDiagrams = fs::path(BLOCKSIM_SOURCE_DIR) / "diagrams";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ServeUnits : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_.write("outside.xml", "<diagram/>");
    scratch_.write("served/sub/d.xml", "<diagram name=\"d\"/>");
    scratch_.write("served/lib.xml", "<library name=\"l\"/>");
  }
  testing::ScratchDir scratch_{"blocksim_serve"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(ServeUnits, ResolvesOnlyPathsInsideTheFolder) {
  const ServedTree tree(dir_ / "served");
  EXPECT_EQ(tree.existing_file("sub/d.xml"), fs::canonical(dir_ / "served" / "sub" / "d.xml"));
  EXPECT_EQ(tree.existing_file("sub/./d.xml"), tree.existing_file("sub/d.xml"));
  for (const std::string& refused : std::vector<std::string>{"../outside.xml", "sub/../../outside.xml", "/etc/passwd", "",
                                                              "sub", "sub\\..\\..\\outside.xml", "missing.xml",
                                                              std::string("sub/d.xml\0x", 11)})
    EXPECT_FALSE(tree.existing_file(refused)) << refused;
  fs::create_symlink(dir_ / "outside.xml", dir_ / "served" / "out.xml");
  fs::create_directory_symlink(dir_, dir_ / "served" / "up");
  EXPECT_FALSE(tree.existing_file("out.xml"));
  EXPECT_FALSE(tree.existing_file("up/outside.xml"));
  EXPECT_FALSE(tree.writable_file("out.xml"));          // a symlink is never written through
  EXPECT_FALSE(tree.writable_file("up/new.xml"));       // nor a folder reached through one
  EXPECT_FALSE(tree.writable_file("nofolder/new.xml"));
  EXPECT_FALSE(tree.writable_file("sub"));
  EXPECT_EQ(tree.writable_file("sub/new.xml"), fs::canonical(dir_ / "served" / "sub") / "new.xml");
  EXPECT_EQ(tree.diagram_files(), std::vector<std::string>{"sub/d.xml"});  // not the library, not through links
  EXPECT_THROW(ServedTree(dir_ / "outside.xml"), InputError);
}

TEST_F(ServeUnits, NoEditsGiveTheFileBackAsItWas) {
  const fs::path file = kDiagrams / "closed_loop_cascade.xml";
  std::string error;
  auto source = read_source_file(file, error);
  ASSERT_TRUE(source) << error;
  apply_edits(source->doc, nlohmann::json::object());
  EXPECT_EQ(source->text(), slurp(file));  // blank lines and comments included
}

// A view of the file, edited as the editor does: add a Gain fed by the plant's x,
// log it, drop a wire and put it back, move a block.
TEST_F(ServeUnits, EditsChangeOnlyWhatTheyName) {
  const fs::path file = kDiagrams / "examples" / "first_order_lag.xml";
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS);
  const ServedTree tree(kDiagrams);
  nlohmann::json view = diagram_view(doc, file, tree);
  nlohmann::json blocks = view["top"]["blocks"];
  blocks.push_back({{"name", "twice"}, {"type", "Gain"}, {"kind", "block"}, {"params", {{"K", "2"}}},
                    {"x", 100.4}, {"y", -20}});
  blocks[0]["params"]["final"] = "3";
  nlohmann::json wires = nlohmann::json::array();
  for (const auto& w : view["top"]["wires"]) wires.push_back({{"from", w["from"]}, {"to", w["to"]}});
  wires.push_back({{"from", "lag.y"}, {"to", {"twice.u"}}});
  apply_edits(doc, {{"blocks", blocks}, {"wires", wires}});
  const std::string text = document_text(doc);
  EXPECT_NE(text.find("<block type=\"Step\" name=\"u\" time=\"0.5\" final=\"3\"/>"), std::string::npos) << text;
  EXPECT_NE(text.find("<block type=\"TransferFunction\" name=\"lag\" num=\"K\" den=\"tau, 1\"/>\n"
                      "  <block type=\"Gain\" name=\"twice\" K=\"2\" x=\"100\" y=\"-20\"/>\n"
                      "  <connect from=\"u\" to=\"lag\"/>\n"
                      "  <connect from=\"lag.y\" to=\"twice.u\"/>"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("<!-- A first-order lag"), std::string::npos);
  EXPECT_TRUE(validate_text(text, file)["ok"]) << validate_text(text, file).dump();  // x, y are no parameters

  // Removing the new block takes it out, and the wire the editor dropped with it.
  blocks.erase(blocks.end() - 1);
  wires.erase(wires.end() - 1);
  apply_edits(doc, {{"blocks", blocks}, {"wires", wires}});
  EXPECT_EQ(document_text(doc).find("twice"), std::string::npos);
}

TEST_F(ServeUnits, MalformedEditsAreInputErrors) {
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((kDiagrams / "closed_loop_cascade.xml").c_str()), tinyxml2::XML_SUCCESS);
  for (const char* bad : {R"({"blocks": 3})", R"({"blocks": [{"name": "a", "type": "Gain", "kind": "gadget"}]})",
                          R"({"blocks": [{"name": "a", "type": "Gain", "kind": "block", "params": {"K": 2}}]})",
                          R"({"wires": [{"from": "a", "to": "b"}]})", R"({"parameters": [{"name": "ML", "value": 5}]})",
                          R"({"blocks": [{"name": "a", "type": "Gain", "kind": "block", "x": "left", "y": 1}]})"})
    EXPECT_THROW(apply_edits(doc, nlohmann::json::parse(bad)), InputError) << bad;
}

TEST_F(ServeUnits, TheVerdictNamesTheBlockAndParameter) {
  const fs::path file = kDiagrams / "examples" / "first_order_lag.xml";
  std::string text = slurp(file);
  text.replace(text.find("den=\"tau, 1\""), 12, "den=\"0, 1\"  ");
  const nlohmann::json verdict = validate_text(text, file);
  ASSERT_FALSE(verdict["ok"]);
  const nlohmann::json& e = verdict["errors"][0];
  EXPECT_EQ(e["element"], "block");
  EXPECT_EQ(e["name"], "lag");
  EXPECT_EQ(e["line"], 11);
  EXPECT_EQ(e["param"], "den");
  // The loader's own message, word for word.
  try {
    load_diagram_text(text, file.string());
    FAIL() << "the loader accepted it";
  } catch (const InputError& loader) {
    EXPECT_EQ(e["message"], loader.what());
  }
}

TEST_F(ServeUnits, TheViewHasSubsystemTypesWithTheirInsides) {
  const fs::path file = kDiagrams / "closed_loop_cascade.xml";
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS);
  const nlohmann::json view = diagram_view(doc, file, ServedTree(kDiagrams));
  EXPECT_EQ(view["name"], "closed_loop_cascade");
  ASSERT_TRUE(view["defines"].contains("CascadeController"));
  const auto& ctrl = view["defines"]["CascadeController"];
  EXPECT_EQ(ctrl["file"], "lib/controllers.xml");
  std::vector<std::string> inports;
  for (const auto& p : ctrl["inports"]) inports.push_back(p["name"]);
  EXPECT_EQ(inports, (std::vector<std::string>{"ref", "dref", "x", "v"}));
  // A file outside the served folder is not read for its definitions.
  const nlohmann::json narrow = diagram_view(doc, file, ServedTree(dir_ / "served"));
  EXPECT_TRUE(narrow["defines"].empty());
}

TEST_F(ServeUnits, TheChannelStreamsColumnsRowsAndTheEnd) {
  RunChannel channel;
  RunChannel::Cursor cursor;
  EXPECT_EQ(channel.next_events(cursor, std::chrono::milliseconds(1)), "");
  channel.start({"time", "y"}, {"s", "m"});
  const double row1[] = {0, 1.5}, row2[] = {0.1, 2};
  EXPECT_TRUE(channel.add_row(row1));
  EXPECT_EQ(channel.next_events(cursor, std::chrono::milliseconds(1)),
            "event: columns\ndata: {\"columns\":[\"time\",\"y\"],\"units\":[\"s\",\"m\"]}\n\n"
            "event: rows\ndata: [[0.0,1.5]]\n\n");
  channel.request_stop();
  EXPECT_FALSE(channel.add_row(row2));  // the simulator stops after this row
  channel.finish({{"summary", {{"status", "stopped"}}}});
  EXPECT_TRUE(channel.finished());
  EXPECT_EQ(channel.next_events(cursor, std::chrono::milliseconds(1)),
            "event: rows\ndata: [[0.1,2.0]]\n\nevent: end\ndata: {\"summary\":{\"status\":\"stopped\"}}\n\n");
  RunChannel::Cursor late;  // a reader who comes late sees it all
  EXPECT_NE(channel.next_events(late, std::chrono::milliseconds(1)).find("[[0.0,1.5],[0.1,2.0]]"), std::string::npos);
}

TEST_F(ServeUnits, OnStartAnnouncesTheColumnsBeforeTheFirstRow) {
  RunRequest request;
  request.diagram = (kDiagrams / "examples" / "first_order_lag.xml").string();
  std::vector<std::string> announced;
  int rows_before_start = 0, rows = 0;
  request.on_start = [&](const std::vector<std::string>& columns, const std::vector<std::string>& units) {
    announced = columns;
    rows_before_start = rows;
    EXPECT_EQ(units.front(), "s");
  };
  request.on_row = [&](std::span<const double>) { return ++rows, true; };
  const RunOutcome outcome = run_diagram(request);
  EXPECT_EQ(announced, outcome.result.columns);
  EXPECT_EQ(rows_before_start, 0);
  EXPECT_EQ(rows, 401);
}

TEST_F(ServeUnits, ThePaletteIsTheRegistry) {
  const nlohmann::json palette = palette_json();
  const nlohmann::json* sum = nullptr;
  for (const auto& t : palette)
    if (t["type"] == "Sum") sum = &t;
  ASSERT_NE(sum, nullptr);
  EXPECT_EQ((*sum)["ports"]["inputs"].size(), 2u);  // the default signs "++"
  bool has_signs = false;
  for (const auto& p : (*sum)["params"]) has_signs |= p["name"] == "signs" && p["kind"] == "text";
  EXPECT_TRUE(has_signs);
}

}  // namespace
}  // namespace blocksim::serve
