// The run report in a real browser: Debian's chromium, headless, loads the page from
// disk (no network), its script runs without an error and draws one uPlot canvas
// per panel. Label `browser` (tests/CMakeLists.txt).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "cli_support.h"

namespace blocksim {
namespace report_browser_test {

using ::testing::HasSubstr;
using ::testing::Not;

class ReportBrowser : public cli_testing::CliTest {
 protected:
  // The DOM after the page's scripts ran; chromium's own profile in the scratch dir so
  // that parallel tests never share one.
  std::string rendered_dom(const std::filesystem::path& page) const {
    const std::filesystem::path dom = path("dom.html"), log = path("chromium.log");
    // --enable-logging=stderr: the page's console, an uncaught exception included, goes to the log.
    const std::string cmd = "timeout 90 chromium --headless --no-sandbox --disable-gpu --no-first-run --enable-logging=stderr "
                            "--user-data-dir=" + cli_testing::quote(path("profile").string()) +
                            " --dump-dom " + cli_testing::quote("file://" + page.string()) + " > " +
                            cli_testing::quote(dom.string()) + " 2> " + cli_testing::quote(log.string());
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(status, 0) << cli_testing::slurp(log);
    log_ = cli_testing::slurp(log);
    return cli_testing::slurp(dom);
  }
  mutable std::string log_;  // chromium's stderr of the last page
};

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(ReportBrowser, TheReportsScriptRunsAndDrawsEveryPanel) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0) << "chromium is missing: run tools/bootstrap";
  const std::string diagram = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";
  Result r = run({"run", diagram, "--t-end", "1", "--out", path("c.csv").string(), "--report",
                  path("c.html").string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string dom = rendered_dom(path("c.html"));
  EXPECT_THAT(dom, HasSubstr("data-report-status=\"ok\""));
  EXPECT_THAT(log_, Not(HasSubstr("Uncaught"))) << log_;
  // One panel per distinct unit of the logged signals: m, V, m/s, Pa, kg/s, N.
  std::smatch panels;
  ASSERT_TRUE(std::regex_search(dom, panels, std::regex("<body[^>]*data-panels=\"(\\d+)\"")));
  EXPECT_EQ(panels[1].str(), "6");
  EXPECT_EQ(count_of(dom, "<canvas"), 6u);
  EXPECT_EQ(count_of(dom, "class=\"uplot"), 6u);
  EXPECT_THAT(dom, HasSubstr("<svg"));  // the drawing
}

}  // namespace
}  // namespace blocksim
