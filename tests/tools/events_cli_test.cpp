// `blocksim run --events`, `--no-zero-crossing` and `check` on hybrid diagrams, as a
// user runs them: a subprocess, its exit code, output and files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"

namespace blocksim {
namespace events_cli_test {

namespace fs = std::filesystem;
using cli_testing::slurp;
using ::testing::HasSubstr;

const std::string kExamples = BLOCKSIM_SOURCE_DIR "/diagrams/examples/";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

using EventsCli = cli_testing::CliTest;

TEST_F(EventsCli, EventsFileListsEveryCrossing) {
  const std::string events = path("relay_events.csv"), json = path("relay.json");
  Result r = run({"run", kExamples + "relay_oscillator.xml", "--out", path("relay.csv"), "--events", events, "--json",
                  json});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("events: 10 zero crossings, 0 sample hits"));
  auto rows = lines(slurp(events));
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_EQ(rows[0], "time,block,surface,direction");
  EXPECT_EQ(rows[1], "0.25,relay,switch,rising");
  // Located within CVODE's root tolerance (100 ulp of t + h): 17 digits show it.
  EXPECT_NEAR(std::stod(rows[2]), 0.75, 1e-9);
  EXPECT_THAT(rows[2], ::testing::EndsWith(",relay,switch,falling"));
  EXPECT_NEAR(std::stod(rows[10]), 4.75, 1e-9);  // 17 digits: 4.7500000000002
  EXPECT_THAT(rows[10], ::testing::EndsWith(",relay,switch,falling"));
  auto j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["events"]["zero_crossing"], true);
  EXPECT_EQ(j["events"]["crossings"], 10);
  EXPECT_GT(j["events"]["root_evals"].get<long>(), 0);
  EXPECT_TRUE(j["warnings"].empty());
  // No temporary file is left beside the log.
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_THAT(e.path().string(), ::testing::Not(HasSubstr(".tmp.")));
}

TEST_F(EventsCli, NoZeroCrossingDetectsNothing) {
  const std::string events = path("ball_events.csv"), json = path("ball.json");
  Result r = run({"run", kExamples + "bouncing_ball.xml", "--no-zero-crossing", "--out", path("ball.csv"), "--events",
                  events, "--json", json, "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(slurp(events)), std::vector<std::string>{"time,block,surface,direction"});
  auto j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["events"]["zero_crossing"], false);
  EXPECT_EQ(j["events"]["crossings"], 0);
}

// x' = -sign(x) from 1: at t = 1 every crossing sends x straight back (chattering).
void write_sliding_mode(const std::string& diagram) {
  std::ofstream(diagram) << R"xml(<?xml version="1.0"?>
<diagram name="sliding" version="1">
  <block type="Integrator" name="x" x0="1"/>
  <block type="Sign" name="s"/>
  <block type="Gain" name="neg" K="-1"/>
  <connect from="x" to="s"/>
  <connect from="s" to="neg"/>
  <connect from="neg" to="x"/>
  <log signal="x" as="x"/>
  <simulation t_end="1.0001" output_interval="1e-4"/>
</diagram>
)xml";
}

TEST_F(EventsCli, ChatteringWarningGoesToStderrAndTheRunSucceeds) {
  const std::string diagram = path("sliding.xml");
  write_sliding_mode(diagram);
  Result r = run({"run", diagram, "--max-consecutive-crossings", "5", "--out", path("sliding.csv"), "--json",
                  path("sliding.json"), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_THAT(r.err, HasSubstr("sliding.xml: warning: zero-crossing detection of 's' suspended at t = 1 after 5 "
                               "consecutive crossings"));
  auto j = nlohmann::json::parse(slurp(path("sliding.json")));
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["events"]["crossings"], 5);
}

TEST_F(EventsCli, TheSummaryOfARunWithSuspendedDetectionEndsWithItsWarning) {
  // The sliding mode above, without -q: the summary on stdout, then the warning on
  // stderr, once, naming the block, the time and the count; the JSON holds the same.
  const std::string diagram = path("sliding.xml");
  write_sliding_mode(diagram);
  Result r = run({"run", diagram, "--max-consecutive-crossings", "7", "--out", path("sliding.csv"), "--json",
                  path("sliding.json")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("sliding: 3 blocks, 1 states, t = 0 .. 1.0001 s, 10002 rows -> "));
  EXPECT_THAT(r.out, HasSubstr("  events: 7 zero crossings, 0 sample hits\n"));
  const std::string warning = diagram + ": warning: zero-crossing detection of 's' suspended at t = 1 after 7 "
                              "consecutive crossings, each within 1e-09 s of the previous one (chattering); its "
                              "modes now follow its signals\n";
  EXPECT_EQ(r.err, warning);
  auto j = nlohmann::json::parse(slurp(path("sliding.json")));
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0].get<std::string>() + "\n", warning.substr(diagram.size() + 11));
  EXPECT_EQ(j["status"], "ok");
}

TEST_F(EventsCli, CheckListsSurfacesAndRates) {
  Result r = run({"check", kExamples + "closed_loop_cascade_discrete.xml"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("zero crossings: 5 surfaces\n"));
  EXPECT_THAT(r.out, HasSubstr("  plant/valve: u=0\n"));
  EXPECT_THAT(r.out, HasSubstr("  plant/piston: retracted_stop extended_stop\n"));
  EXPECT_THAT(r.out, HasSubstr("  ctrl/limit: lower upper\n"));
  EXPECT_THAT(r.out, HasSubstr("sample rates: 1\n  Ts 0.001 s: ctrl/sample_ref ctrl/sample_dref ctrl/sample_x "
                               "ctrl/sample_v ctrl/pid\n"));
}

}  // namespace
}  // namespace blocksim
