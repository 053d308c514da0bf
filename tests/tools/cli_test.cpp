// The `blocksim` command as a user runs it: a subprocess, its exit code, stdout,
// stderr and the files it writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"

namespace blocksim {
namespace cli_test {

namespace fs = std::filesystem;
using cli_testing::slurp;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

const std::string kLag = BLOCKSIM_SOURCE_DIR "/diagrams/examples/first_order_lag.xml";

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[static_cast<size_t>(it - header.begin())]);
    return v;
  }
};

Csv read_csv(const fs::path& p) {
  Csv csv;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line)) return csv;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::vector<double> row;
    for (std::string cell; std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    EXPECT_EQ(row.size(), csv.header.size()) << line;
    csv.rows.push_back(row);
  }
  return csv;
}

class Cli : public cli_testing::CliTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) const {
    fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  // Files in the temp dir, to see that nothing half-written is left behind.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};


TEST_F(Cli, RunWritesTheCsv) {
  Result r = run({"run", kLag, "--out", path("lag.csv").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, HasSubstr("first_order_lag: 2 blocks, 1 states, t = 0 .. 4 s, 401 rows -> "));
  Csv csv = read_csv(path("lag.csv"));
  EXPECT_THAT(csv.header, ::testing::ElementsAre("time", "u", "y"));
  ASSERT_EQ(csv.rows.size(), 401u);
  // y = K (1 - e^-(t - 0.5)/tau) after the step at 0.5, K = 2, tau = 0.5.
  std::vector<double> t = csv.column("time"), u = csv.column("u"), y = csv.column("y");
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(u[i], t[i] < 0.5 ? 0.0 : 1.0);
    EXPECT_NEAR(y[i], t[i] < 0.5 ? 0.0 : 2 * (1 - std::exp(-(t[i] - 0.5) / 0.5)), 2e-5) << t[i];
  }
  EXPECT_EQ(files(), (std::vector<std::string>{"lag.csv"}));
}

TEST_F(Cli, SetOverridesChangeTheCsv) {
  Result r = run({"run", kLag, "--set", "K=3", "--set", "tau=0.25*2", "--out", path("k3.csv").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");  // --quiet
  Csv csv = read_csv(path("k3.csv"));
  EXPECT_NEAR(csv.column("y").back(), 3 * (1 - std::exp(-7.0)), 1e-4);
}

TEST_F(Cli, SimulationOptionsOverrideTheDiagram) {
  Result r = run({"run", kLag, "--t-end", "1", "--output-interval", "0.1", "--solver", "rk4", "--fixed-step", "1e-3",
                  "--out", path("o.csv").string(), "--json", path("o.json").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  Csv csv = read_csv(path("o.csv"));
  ASSERT_EQ(csv.rows.size(), 11u);
  EXPECT_DOUBLE_EQ(csv.column("time").back(), 1.0);
  nlohmann::json j = nlohmann::json::parse(slurp(path("o.json")));
  EXPECT_EQ(j["solver"]["name"], "rk4");
  EXPECT_EQ(j["solver"]["steps"], 1000);
}

TEST_F(Cli, OutputTimesGiveExactlyThoseRows) {
  Result r = run({"run", kLag, "--output-times", "3, 0.5, 1", "--out", path("t.csv").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  Csv csv = read_csv(path("t.csv"));
  EXPECT_EQ(csv.column("time"), (std::vector<double>{0.5, 1, 3}));
}

TEST_F(Cli, JsonSummaryHasParametersSolverStatsAndWallTimes) {
  Result r = run({"run", kLag, "--set", "K=4", "--out", path("lag.csv").string(), "--json", path("lag.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(path("lag.json")));
  EXPECT_EQ(j["diagram"], "first_order_lag");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["parameters"]["K"]["value"], 4.0);
  EXPECT_EQ(j["parameters"]["K"]["expression"], "4");
  EXPECT_EQ(j["parameters"]["tau"]["unit"], "s");
  EXPECT_EQ(j["simulation"]["rows"], 401);
  EXPECT_EQ(j["simulation"]["t_end"], 4.0);
  EXPECT_EQ(j["simulation"]["states"], 1);
  EXPECT_EQ(j["solver"]["name"], "cvode-bdf");
  EXPECT_EQ(j["solver"]["rtol"], 1e-6);
  EXPECT_GT(j["solver"]["steps"].get<long>(), 10);
  EXPECT_GT(j["solver"]["rhs_evals"].get<long>(), j["solver"]["steps"].get<long>());
  EXPECT_GE(j["solver"]["jac_evals"].get<long>(), 1);
  EXPECT_TRUE(j["solver"]["error_test_failures"].is_number_integer());
  EXPECT_TRUE(j["solver"]["nonlinear_failures"].is_number_integer());
  EXPECT_EQ(j["solver"]["restarts"], 1);  // at the step
  ASSERT_TRUE(j["wall_s"]["load"].is_number());
  ASSERT_TRUE(j["wall_s"]["solve"].is_number());
  EXPECT_GT(j["wall_s"]["load"].get<double>(), 0.0);
  EXPECT_GT(j["wall_s"]["solve"].get<double>(), 0.0);
  EXPECT_LT(j["wall_s"]["load"].get<double>() + j["wall_s"]["solve"].get<double>(), 10.0);
  EXPECT_EQ(j["columns"], nlohmann::json({"time", "u", "y"}));
  EXPECT_EQ(files(), (std::vector<std::string>{"lag.csv", "lag.json"}));
}

TEST_F(Cli, StepMetricsInTheJsonMatchTheLagByHand) {
  // K = 1: y = 1 - e^-(t - 0.5)/tau after the step at 0.5, tau = 0.5. Rise 10 -> 90 %:
  // tau ln 9; 2 % settling, from the step (found in u): tau ln 50; no overshoot.
  Result r = run({"run", kLag, "--set", "K=1", "--metrics", "step", "--signal", "y", "--ref", "u", "--out",
                  path("m.csv").string(), "--json", path("m.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("metrics (step, y vs u, from the step at 0.5 s):"));
  nlohmann::json m = nlohmann::json::parse(slurp(path("m.json")))["metrics"];
  EXPECT_EQ(m["kind"], "step");
  EXPECT_NEAR(m["rise_time_s"].get<double>(), 0.5 * std::log(9.0), 2e-3);  // 10 ms grid, linear interpolation
  EXPECT_NEAR(m["settling_time_s"].get<double>(), 0.5 * std::log(50.0), 2e-3);
  EXPECT_EQ(m["step_time_s"], 0.5);
  EXPECT_NEAR(m["overshoot_percent"].get<double>(), 0.0, 1e-6);
}

TEST_F(Cli, MetricsOfAnAbsentColumnExit2AndWriteNothing) {
  Result r = run({"run", kLag, "--metrics", "step", "--signal", "x", "--ref", "u", "--out", path("m.csv").string(),
                  "--json", path("m.json").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "error: --metrics step: no logged column 'x' for the step metrics (columns: time, u, y) (choose with "
            "--signal, --ref, --ref-value, --step-time)\n");
  EXPECT_TRUE(files().empty());
}

// The examples of diagrams/README.md run as the guide says.
TEST_F(Cli, EveryExampleDiagramChecksAndRuns) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(BLOCKSIM_SOURCE_DIR "/diagrams/examples")) {
    if (e.path().extension() != ".xml") continue;
    ++n;
    Result c = run({"check", e.path().string()});
    EXPECT_EQ(c.code, 0) << e.path() << c.err;
    Result r = run({"run", e.path().string(), "--out", path("ex.csv").string(), "-q"});
    EXPECT_EQ(r.code, 0) << e.path() << r.err;
  }
  EXPECT_GE(n, 2);
}

TEST_F(Cli, PiLoopExampleIsTheFirstOrderLoopItSaysItIs) {
  // Kp/Ki = tau cancels the plant pole: x = 1 - e^-(wc (t - 0.5)), wc = 4 rad/s.
  Result r = run({"run", BLOCKSIM_SOURCE_DIR "/diagrams/examples/pi_loop.xml", "--metrics", "step", "--out",
                  path("pi.csv").string(), "--json", path("pi.json").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  Csv csv = read_csv(path("pi.csv"));
  std::vector<double> t = csv.column("time"), x = csv.column("x");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(x[i], t[i] < 0.5 ? 0.0 : 1 - std::exp(-4 * (t[i] - 0.5)), 2e-5) << t[i];
  nlohmann::json m = nlohmann::json::parse(slurp(path("pi.json")))["metrics"];
  EXPECT_NEAR(m["rise_time_s"].get<double>(), std::log(9.0) / 4, 2e-3);
  EXPECT_NEAR(m["settling_time_s"].get<double>(), std::log(50.0) / 4, 2e-3);  // from the step at 0.5 s
  EXPECT_NEAR(m["overshoot_percent"].get<double>(), 0.0, 1e-6);
}

TEST_F(Cli, UnknownSetNameExits2AndWritesNothing) {
  Result r = run({"run", kLag, "--set", "Kp=1", "--out", path("x.csv").string(), "--json", path("x.json").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, kLag + ": error: --set Kp: diagram 'first_order_lag' has no parameter 'Kp'; did you mean 'K'? "
                          "(parameters: K, tau)\n");
  EXPECT_FALSE(fs::exists(path("x.csv")));
  EXPECT_TRUE(files().empty());
}

// A subsystem's parameter set without its path, or with a misspelt one: the message
// says where it is and which instances there are.
TEST_F(Cli, UnknownSetNameSuggestsTheSubsystemParameter) {
  const std::string cascade = BLOCKSIM_SOURCE_DIR "/diagrams/closed_loop_cascade.xml";
  for (const std::string name : {"Cf", "plnt/Cf"}) {
    Result r = run({"run", cascade, "--set", name + "=0.5", "--out", path("x.csv").string()});
    EXPECT_EQ(r.code, 2) << name;
    EXPECT_THAT(r.err, ::testing::StartsWith(cascade + ": error: --set " + name + ": ")) << name;
    EXPECT_THAT(r.err, HasSubstr("; did you mean 'plant/Cf'? (")) << name;
    EXPECT_THAT(r.err, HasSubstr(": ctrl, ctrl/position, plant)\n")) << name;
    EXPECT_FALSE(fs::exists(path("x.csv")));
  }
}

TEST_F(Cli, MalformedXmlExits2WithFileAndLine) {
  fs::path bad = write("bad.xml", "<diagram>\n  <block type=\"Gain\" name=\"g\">\n</diagram>\n");
  Result r = run({"run", bad.string(), "--out", path("bad.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, MatchesRegex(".*/bad\\.xml:2: error: malformed XML: .*\n"));
  EXPECT_FALSE(fs::exists(path("bad.csv")));
}

TEST_F(Cli, BadDiagramsExit2WithFileLineAndTheBlock) {
  struct Case {
    std::string xml;
    int line;
    std::string message;
  };
  std::vector<Case> cases = {
      {"<diagram>\n  <block type=\"Constant\" name=\"c\"/>\n  <block type=\"Gian\" name=\"g\"/>\n</diagram>\n", 3,
       "block 'g': unknown block type 'Gian' (did you mean Gain?)"},
      {"<diagram>\n  <block type=\"Constant\" name=\"c\"/>\n  <block type=\"Gain\" name=\"g\"/>\n</diagram>\n", 3,
       "input 'g.u' of block 'g' (Gain) is not connected; connect it or feed it a Constant"},
      {"<diagram>\n  <block type=\"Gain\" name=\"g\" K=\"1/0\"/>\n</diagram>\n", 2,
       "block 'g' (Gain): parameter 'K' is not finite: '1/0' evaluates to inf"},
      {"<diagram>\n  <block type=\"Constant\" name=\"c\"/>\n  <block type=\"Gain\" name=\"g\"/>\n"
       "  <connect from=\"c\" to=\"g.x\"/>\n</diagram>\n",
       4, "block 'g' (Gain) has no input port 'x' (inputs: u)"},
  };
  for (const auto& c : cases) {
    fs::path f = write("d.xml", c.xml);
    Result r = run({"run", f.string(), "--out", path("d.csv").string()});
    EXPECT_EQ(r.code, 2) << c.message;
    EXPECT_EQ(r.err, f.string() + ":" + std::to_string(c.line) + ": error: " + c.message + "\n");
    EXPECT_FALSE(fs::exists(path("d.csv")));
  }
}

TEST_F(Cli, SolverFailureExits3AndKeepsTheRowsUpToIt) {
  fs::path f = write("nan.xml", cli_testing::kNanDiagram);
  Result r = run({"run", f.string(), "--out", path("nan.csv").string(), "--json", path("nan.json").string()});
  EXPECT_EQ(r.code, 3);
  EXPECT_THAT(r.err, ContainsRegex("^" + f.string() + ": error: solver failed at t = 0\\.05: non-finite output 'root\\.y'"));
  EXPECT_THAT(r.err, HasSubstr("the CSV keeps the 51 rows computed before the failure"));
  Csv csv = read_csv(path("nan.csv"));
  ASSERT_EQ(csv.rows.size(), 51u);
  EXPECT_DOUBLE_EQ(csv.column("time").back(), 0.05);
  nlohmann::json j = nlohmann::json::parse(slurp(path("nan.json")));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NEAR(j["failure"]["time"].get<double>(), 0.05, 1e-6);
  EXPECT_THAT(j["failure"]["message"].get<std::string>(), HasSubstr("root.y"));
  EXPECT_EQ(j["simulation"]["rows"], 51);
  // Nothing else: no temporary files left beside the outputs.
  EXPECT_EQ(files(), (std::vector<std::string>{"nan.csv", "nan.json", "nan.xml"}));
}

TEST_F(Cli, BadCommandLinesExit2) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {},
           {"run"},
           {"run", path("missing.xml").string()},
           {"run", kLag, "--solver", "euler"},
           {"run", kLag, "--set", "K"},
           {"run", kLag, "--rtol", "-1"},
           {"run", kLag, "--metrics", "bogus"},
           {"run", kLag, "--output-times", "1,"},
           {"frobnicate"},
       }) {
    Result r = run(args);
    std::string text;
    for (const auto& a : args) text += a + " ";
    EXPECT_EQ(r.code, 2) << text;
    EXPECT_THAT(r.err, HasSubstr("error: ")) << text;
  }
}

TEST_F(Cli, OutputTimesOutsideTheRunExit2) {
  Result r = run({"run", kLag, "--output-times", "1, 5", "--out", path("x.csv").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("error: output_times: output time 5 is outside [0, 4]"));
  EXPECT_FALSE(fs::exists(path("x.csv")));
}

TEST_F(Cli, CheckPrintsOrderStatesAndParameters) {
  Result r = run({"check", kLag, "--set", "tau=2*0.25"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("diagram 'first_order_lag', 2 blocks, 1 connections"));
  EXPECT_THAT(r.out, HasSubstr("  K = 2 [-]\n"));
  EXPECT_THAT(r.out, HasSubstr("  tau = 0.5 [s]   (2*0.25)\n"));
  EXPECT_THAT(r.out, HasSubstr("execution order:\n  1. lag\n  2. u\n"));
  EXPECT_THAT(r.out, HasSubstr("states: 1\n  lag.x  x0 = 0  nominal 1\n"));
  EXPECT_THAT(r.out, HasSubstr("algebraic loops: none"));
  EXPECT_THAT(r.out, HasSubstr("logged: u, y\n"));
  EXPECT_THAT(r.out, ::testing::EndsWith("ok\n"));
}

const char* kLoopDiagram = R"xml(<diagram>
  <block type="Constant" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Gain" name="g1"/>
  <block type="Gain" name="g2"/>
  <connect from="c" to="s.in1"/>
  <connect from="s" to="g1"/>
  <connect from="g1" to="g2"/>
  <connect from="g2" to="s.in2"/>
  <log signal="s" as="s"/>
  <simulation t_end="1" output_interval="0.5"/>
</diagram>
)xml";

TEST_F(Cli, CheckReportsALoopItsTearingAndTheSolver) {
  fs::path f = write("loop.xml", kLoopDiagram);
  Result r = run({"check", f.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("algebraic loops: 1 (solved with IDA)\n"));
  EXPECT_THAT(r.out, ContainsRegex("  loop 1: (s|g1|g2)\\.y, (s|g1|g2)\\.y, (s|g1|g2)\\.y\n"
                                   "    tearing: (s|g1|g2)\\.y \\(1 unknown\\)\n"
                                   "    solver: ida\n"));
  EXPECT_THAT(r.out, HasSubstr("\nsolver: ida, rtol 1e-06"));
  EXPECT_THAT(r.out, ::testing::EndsWith("ok\n"));
}

TEST_F(Cli, RunSolvesALoopWithIda) {
  // s = 1 - s: 0.5 at every row.
  fs::path f = write("loop.xml", kLoopDiagram);
  Result r = run({"run", f.string(), "--out", path("loop.csv").string(), "--json", path("loop.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  Csv csv = read_csv(path("loop.csv"));
  ASSERT_EQ(csv.rows.size(), 3u);
  for (double v : csv.column("s")) EXPECT_NEAR(v, 0.5, 1e-12);
  nlohmann::json j = nlohmann::json::parse(slurp(path("loop.json")));
  EXPECT_EQ(j["solver"]["name"], "ida");
}

TEST_F(Cli, OdeSolverOnALoopExits2NamingIt) {
  fs::path f = write("loop.xml", kLoopDiagram);
  std::string rk4 = kLoopDiagram;
  rk4.replace(rk4.find("<simulation"), 11, "<simulation solver=\"rk4\"");
  fs::path g = write("loop_rk4.xml", rk4);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", f.string(), "--solver", "cvode-bdf", "--out", path("loop.csv").string()},
           {"check", g.string()}}) {
    Result r = run(args);
    EXPECT_EQ(r.code, 2) << args[0];
    EXPECT_THAT(r.err, ContainsRegex("loop(_rk4)?\\.xml:[345]: error: algebraic loop through ")) << args[0];
    EXPECT_THAT(r.err, HasSubstr("cannot solve algebraic loops; use ida")) << args[0];
  }
  EXPECT_FALSE(fs::exists(path("loop.csv")));
}

TEST_F(Cli, SingularLoopExits3NamingItsPortsAndTheTime) {
  // s = 1 + s has no solution.
  fs::path f = write("singular.xml", R"xml(<diagram>
  <block type="Constant" name="c"/>
  <block type="Sum" name="s" signs="++"/>
  <connect from="c" to="s.in1"/>
  <connect from="s" to="s.in2"/>
  <log signal="s" as="s"/>
  <simulation t_end="1" output_interval="0.1"/>
</diagram>
)xml");
  Result r = run({"run", f.string(), "--out", path("s.csv").string()});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_THAT(r.err, ContainsRegex("error: solver failed at t = 0: IDACalcIC failed at t = 0: "));
  EXPECT_THAT(r.err, HasSubstr("algebraic loop through s.y (tearing s.y)"));
}

TEST_F(Cli, BlocksListsEveryTypeWithPortsAndParameters) {
  Result r = run({"blocks"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Gain  [math]  y = K*u"));
  EXPECT_THAT(r.out, HasSubstr("  K = 1 [-] (scalar): gain\n"));
  EXPECT_THAT(r.out, HasSubstr("TransferFunction  [continuous]"));
  Result md = run({"blocks", "--markdown"});
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_THAT(md.out, ::testing::StartsWith("# Block reference\n"));
  EXPECT_THAT(md.out, HasSubstr("### Gain\n"));
  EXPECT_THAT(md.out, HasSubstr("| K | 1 | - | scalar | gain |\n"));
}

}  // namespace
}  // namespace blocksim
