// The self-contained HTML report (framework/io/html_report.h): the drawing inline,
// the tables, the plotting library inline, one data block per column with its rows,
// a long record reduced to its envelope, and nothing fetched from the network.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "framework/io/html_report.h"
#include "framework/io/report_assets.h"

namespace blocksim {
namespace html_report_test {

using ::testing::HasSubstr;
using ::testing::Not;

SimulationResult ramp_result(size_t rows) {
  SimulationResult r;
  r.columns = {"time", "x", "v</script>"};  // a name that must not close a script block
  for (size_t k = 0; k < rows; ++k) {
    const double t = 0.01 * static_cast<double>(k);
    r.values.insert(r.values.end(), {t, 2 * t, k == 3 ? NAN : 1.0});
  }
  return r;
}

std::string report_text(const SimulationResult& r) {
  HtmlReport report{"demo <report>", {{"Study", {"a", "b"}, {{"1", "two"}}}}, {}};
  ReportRun run;
  run.heading = "lag";
  run.source = "diagrams/lag.xml";
  run.drawing_svg = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><g id=\"graph0\"/></svg>\n";
  run.tables.push_back({"Parameters", {"parameter", "value", "unit", "set by"}, {{"K", "2", "-", "--set"}}});
  run.result = &r;
  run.units = {"s", "m", "m/s"};
  report.runs.push_back(run);
  std::ostringstream out;
  write_html_report(out, report);
  return out.str();
}

// The JSON of every <script class="signal-data"> block. Found with find, not std::regex:
// libstdc++'s regex recurses once per character of a match, and a long record's block
// overflowed the stack under AddressSanitizer.
std::vector<nlohmann::json> data_blocks(const std::string& html) {
  std::vector<nlohmann::json> blocks;
  const std::string open = R"(<script type="application/json" class="signal-data")", close = "</script>";
  for (size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
    const size_t body = html.find('>', at) + 1, end = html.find(close, body);
    if (body == 0 || end == std::string::npos) break;
    blocks.push_back(nlohmann::json::parse(html.substr(body, end - body)));
  }
  return blocks;
}

TEST(HtmlReport, IsOnePageWithTheLibraryInlineAndNoNetwork) {
  ASSERT_TRUE(report_assets().has_library()) << "run tools/bootstrap (npm ci in web/report)";
  const std::string html = report_text(ramp_result(50));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_THAT(html, HasSubstr("<title>demo &lt;report&gt;</title>"));
  EXPECT_THAT(html, HasSubstr(std::string(report_assets().library_script.substr(0, 200))));
  EXPECT_THAT(html, HasSubstr("uPlot 1.6"));
  EXPECT_THAT(html, Not(HasSubstr("<script src")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr("https://cdn")));
  // The drawing inline, without its XML prologue.
  EXPECT_THAT(html, HasSubstr("<figure class=\"drawing\">\n<svg xmlns="));
  EXPECT_THAT(html, Not(HasSubstr("<?xml")));
  EXPECT_THAT(html, HasSubstr("<caption>Parameters</caption>"));
  EXPECT_THAT(html, HasSubstr("<td>--set</td>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"number\">2</td>"));
  EXPECT_THAT(html, HasSubstr("<caption>Study</caption>"));
  // Every element opened is closed (a rough count, enough to catch a lost tag).
  for (const char* tag : {"section", "table", "figure", "script", "style"}) {
    const std::string open = std::string("<") + tag, close = std::string("</") + tag + ">";
    size_t opens = 0, closes = 0;
    for (size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1))
      opens += html[at + open.size()] == '>' || html[at + open.size()] == ' ';
    for (size_t at = html.find(close); at != std::string::npos; at = html.find(close, at + 1)) ++closes;
    EXPECT_EQ(opens, closes) << tag;
  }
}

TEST(HtmlReport, OneDataBlockPerColumnWithEveryRow) {
  const SimulationResult r = ramp_result(50);
  const auto blocks = data_blocks(report_text(r));
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0]["name"], "time");
  EXPECT_EQ(blocks[1]["name"], "x");
  EXPECT_EQ(blocks[1]["unit"], "m");
  EXPECT_EQ(blocks[2]["name"], "v</script>");  // written as v\u003c/script>
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(blocks[c]["rows"], 50);
    EXPECT_EQ(blocks[c]["source_rows"], 50);
    ASSERT_EQ(blocks[c]["values"].size(), 50u);
  }
  EXPECT_EQ(blocks[1]["values"][7].get<double>(), r.values[7 * 3 + 1]);  // the same double
  EXPECT_TRUE(blocks[2]["values"][3].is_null());                         // NaN: a gap
}

TEST(HtmlReport, ALongRecordIsReducedToItsEnvelope) {
  const SimulationResult r = ramp_result(100000);
  const auto blocks = data_blocks(report_text(r));
  ASSERT_EQ(blocks.size(), 3u);
  const size_t kept = blocks[0]["rows"];
  EXPECT_LT(kept, 100000u);
  EXPECT_GE(kept, 2 * kPlotColumns);
  for (const auto& b : blocks) {
    EXPECT_EQ(b["rows"], kept);
    EXPECT_EQ(b["source_rows"], 100000);
    EXPECT_EQ(b["values"].size(), kept);
  }
  EXPECT_EQ(blocks[1]["values"].back().get<double>(), r.values[99999 * 3 + 1]);  // the last row kept
}

TEST(HtmlReport, MalformedInputIsRefused) {
  HtmlReport report{"t", {{"bad", {"a", "b"}, {{"only one"}}}}, {}};
  std::ostringstream out;
  EXPECT_THROW(write_html_report(out, report), std::invalid_argument);
  SimulationResult r = ramp_result(3);
  HtmlReport units{"t", {}, {ReportRun{"run", "", "", {}, &r, {"s"}}}};
  EXPECT_THROW(write_html_report(out, units), std::invalid_argument);
}

}  // namespace
}  // namespace blocksim
