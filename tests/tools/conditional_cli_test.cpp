// Conditional subsystems through the `blocksim` binary: check lists them, draw marks
// their frames (dot) and carries their attributes (JSON, collapsed and expanded),
// run of the shipped example, and bad input: exit 2, FILE:LINE naming the
// subsystem, nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace blocksim {
namespace conditional_cli_test {

using ::testing::HasSubstr;

const std::string kExample = BLOCKSIM_SOURCE_DIR "/diagrams/examples/controller_switching.xml";

class ConditionalCli : public cli_testing::CliTest {};

// A diagram whose subsystem `sub` (on line 5) has these conditional attributes.
std::string with_instance(const std::string& attributes) {
  return R"(<diagram name="bad">
  <define name="G"><inport name="u"/><block type="Gain" name="g"/><connect from="u" to="g"/><outport name="y" from="g"/></define>
  <block type="Step" name="en"/>
  <block type="Integrator" name="i"/>
  <subsystem type="G" name="sub" )" + attributes + R"(/>
  <connect from="en" to="sub.u, i"/>
</diagram>)";
}

TEST_F(ConditionalCli, CheckListsTheConditionalSubsystems) {
  Result r = run({"check", kExample});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("conditional subsystems: 3\n"));
  EXPECT_THAT(r.out, HasSubstr("  manual: enabled by manual_on (outputs reset), 1 block\n"));
  EXPECT_THAT(r.out, HasSubstr("  pi: enabled by automatic (states reset, outputs reset), 4 blocks\n"));
  EXPECT_THAT(r.out, HasSubstr("  display: triggered by clock, 1 block\n"));
  EXPECT_THAT(r.out, HasSubstr("  pi/enable: u\n"));  // its surface
}

TEST_F(ConditionalCli, DrawMarksTheFramesAndTheJsonHasTheAttributes) {
  ASSERT_EQ(run({"draw", kExample, "-o", path("c.dot").string()}).code, 0);
  const std::string dot = cli_testing::slurp(path("c.dot"));
  EXPECT_THAT(dot, HasSubstr("<i>enabled by automatic (states reset, outputs reset)</i>"));
  EXPECT_THAT(dot, HasSubstr("style=\"rounded,dashed\""));
  EXPECT_THAT(dot, HasSubstr("\"pi/enable\" ["));  // the EnablePort inside the frame

  ASSERT_EQ(run({"draw", kExample, "-o", path("c.json").string()}).code, 0);
  const auto expanded = nlohmann::json::parse(cli_testing::slurp(path("c.json")));
  bool found = false;
  for (const auto& f : expanded["frames"])
    if (f["id"] == "display") {
      found = true;
      EXPECT_EQ(f["conditional"]["trigger"], "clock");
    }
  EXPECT_TRUE(found);

  ASSERT_EQ(run({"draw", kExample, "-o", path("d.json").string(), "--depth", "0"}).code, 0);
  const auto collapsed = nlohmann::json::parse(cli_testing::slurp(path("d.json")));
  bool pi = false, wired = false;
  for (const auto& n : collapsed["nodes"])
    if (n["id"] == "pi") {
      pi = true;
      EXPECT_EQ(n["conditional"]["states"], "reset");
      EXPECT_EQ(n["inputs"].back()["name"], "enable");
    }
  for (const auto& w : collapsed["wires"])
    if (w["to"] == "pi" && w["to_port"] == "enable" && w["from"] == "automatic") wired = true;
  EXPECT_TRUE(pi);
  EXPECT_TRUE(wired);
  // The collapsed drawing renders (graphviz accepts the ports).
  ASSERT_EQ(run({"draw", kExample, "-o", path("d.svg").string(), "--depth", "0"}).code, 0);
}

TEST_F(ConditionalCli, TheExampleSwitchesControllersAtTAuto) {
  Result r = run({"run", kExample, "--out", path("out.csv").string(), "--set", "t_auto=2"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(path("out.csv"));
  std::string header, line;
  std::getline(in, header);
  EXPECT_THAT(header, HasSubstr("y_display"));
  bool checked = false;
  while (std::getline(in, line)) {
    double t = 0, u = 0, y = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &u, &y) != 3) continue;
    if (std::abs(t - 1.5) < 1e-9) {
      EXPECT_NEAR(u, 0.5, 1e-9);                         // manual
      EXPECT_NEAR(y, 0.5 * (1 - std::exp(-1.5)), 1e-6);  // y = u_manual (1 - e^-t)
      checked = true;
    }
  }
  EXPECT_TRUE(checked);
}

TEST_F(ConditionalCli, BadConditionalAttributesExit2AndWriteNothing) {
  const auto bad = path("bad.xml");
  std::ofstream(bad) << with_instance(R"(enable="en" outputs="rest")");
  Result r = run({"run", bad.string(), "--out", path("out.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.xml:5: error: subsystem 'sub': outputs 'rest' is not one of held, reset; did you mean 'reset'?"));
  EXPECT_FALSE(std::filesystem::exists(path("out.csv")));
  std::ofstream(bad) << with_instance(R"(trigger="en" trigger_type="up")");
  r = run({"check", bad.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.xml:5: error: subsystem 'sub': trigger_type 'up' is not one of rising, falling, either"));
}

}  // namespace
}  // namespace blocksim
