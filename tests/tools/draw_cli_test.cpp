// `blocksim draw` and `blocksim run --report` through the binary: the drawing in
// each format, collapsed subsystems, the usual errors (unknown diagram, unknown
// format, unwritable output: nothing written), and the report's contents.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.h"

namespace blocksim {
namespace draw_cli_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kCascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";
const std::string kLag = BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml";

class DrawCli : public cli_testing::CliTest {};

TEST_F(DrawCli, DotHasTheCascadesBlocksSubsystemsAndSignals) {
  Result r = run({"draw", kCascade, "-o", path("c.dot").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string dot = cli_testing::slurp(path("c.dot"));
  EXPECT_THAT(dot, HasSubstr("subgraph \"cluster_plant\""));
  EXPECT_THAT(dot, HasSubstr("subgraph \"cluster_ctrl\""));
  EXPECT_THAT(dot, HasSubstr("\"ref\" ["));
  EXPECT_THAT(dot, HasSubstr("[label=\"x\""));      // the logged plant.x
  EXPECT_THAT(dot, HasSubstr("[label=\"x_ref\""));  // the logged ref
}

TEST_F(DrawCli, SvgParsesAsXmlAndPngHasItsSignature) {
  ASSERT_EQ(run({"draw", kCascade, "-o", path("c.svg").string()}).code, 0);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(path("c.svg").c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  ASSERT_EQ(run({"draw", kCascade, "-o", path("c.png").string(), "--depth", "0"}).code, 0);
  const std::string png = cli_testing::slurp(path("c.png"));
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(DrawCli, DepthZeroDrawsEachSubsystemAsOneBlock) {
  ASSERT_EQ(run({"draw", kCascade, "-o", path("c.json").string(), "--depth", "0"}).code, 0);
  const auto j = nlohmann::json::parse(cli_testing::slurp(path("c.json")));
  EXPECT_TRUE(j["frames"].empty());
  std::set<std::string> ids;
  for (const auto& n : j["nodes"]) ids.insert(n["id"].get<std::string>());
  EXPECT_TRUE(ids.count("plant") && ids.count("ctrl") && ids.count("ref"));
  for (const auto& id : ids) EXPECT_EQ(id.find('/'), std::string::npos) << id;
}

TEST_F(DrawCli, BadInputExits2AndWritesNothing) {
  Result r = run({"draw", path("missing.xml").string(), "-o", path("m.svg").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.xml"));
  r = run({"draw", kLag, "-o", path("lag.pdf").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("error: -o '" + path("lag.pdf").string() + "': unknown drawing format '.pdf'"));
  r = run({"draw", kLag, "--set", "nope=1", "-o", path("lag.svg").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("nope"));
  EXPECT_TRUE(fs::is_empty(dir_)) << "a file was written";
}

TEST_F(DrawCli, AnUnwritableOutputExits4AndWritesNothing) {
  std::ofstream(path("file")) << "a regular file, so no folder below it\n";
  Result r = run({"draw", kLag, "-o", path("file/lag.svg").string()});
  EXPECT_EQ(r.code, 4) << r.err;
  fs::create_directory(path("lag.svg"));  // a directory where the file should go
  r = run({"draw", kLag, "-o", path("lag.svg").string()});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_TRUE(fs::is_empty(path("lag.svg")));
}

// The data blocks of a report: name -> (rows, source_rows).
std::map<std::string, std::pair<int, int>> report_blocks(const std::string& html) {
  std::map<std::string, std::pair<int, int>> out;
  const std::regex block(R"(<script type="application/json" class="signal-data"[^>]*>([^<]*)</script>)");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), block); it != std::sregex_iterator(); ++it) {
    const auto j = nlohmann::json::parse((*it)[1].str());
    out[j["name"]] = {j["rows"], j["source_rows"]};
  }
  return out;
}

TEST_F(DrawCli, RunReportHasTheDrawingParametersAndEverySignal) {
  Result r = run({"run", kLag, "--set", "tau=0.7", "--out", path("lag.csv").string(), "--report",
                  path("lag.html").string(), "--metrics", "step", "--signal", "y", "--ref", "u", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = cli_testing::slurp(path("lag.html"));
  // The page is large (the plotting library is inline): say what is missing, not the page.
  for (const std::string& part :
       {std::string("<svg"), std::string("var uPlot="), std::string("<caption>Parameters</caption>"),
        std::string("<td>tau</td><td class=\"number\">0.7</td><td>s</td><td class=\"number\">0.7</td><td>--set</td><td></td>"),
        "<td>K</td><td class=\"number\">2</td><td>-</td><td class=\"number\">2</td><td>default</td><td>" + kLag +
            ":6</td><td>static gain</td>",
        std::string("<caption>Solver statistics</caption>"), std::string("<caption>Metrics</caption>")})
    EXPECT_NE(html.find(part), std::string::npos) << "missing: " << part;
  // One block per CSV column, each with the CSV's rows.
  const std::string csv = cli_testing::slurp(path("lag.csv"));
  const int rows = static_cast<int>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  const auto header = csv.substr(0, csv.find('\n'));
  const auto blocks = report_blocks(html);
  EXPECT_EQ(blocks.size(), static_cast<size_t>(std::count(header.begin(), header.end(), ',') + 1));
  for (const auto& [name, counts] : blocks) {
    EXPECT_THAT(header, HasSubstr(name));
    EXPECT_EQ(counts.first, rows) << name;
    EXPECT_EQ(counts.second, rows) << name;
  }
}

TEST_F(DrawCli, AFailedReportLeavesNoCsv) {
  fs::create_directory(path("r.html"));
  Result r = run({"run", kLag, "--out", path("lag.csv").string(), "--report", path("r.html").string(), "--quiet"});
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_FALSE(fs::exists(path("lag.csv")));
}

}  // namespace
}  // namespace blocksim
