// `blocksim tune`, `blocksim sweep` and `--params` as a user runs them: malformed
// --vary/--grid/--dist/--experiment texts and unknown names exit 2 with an error
// naming the option; tune finds the known optimum and writes a parameter file that
// run loads; sweep files are the same for --jobs 1 and 2 and repeat with a seed.
// Also the shipped tuned gains and reproduce-paper's side-by-side tables.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "framework/studies/diagram_template.h"
#include "framework/io/parameter_file.h"
#include "tools/paper/paper_experiments.h"
#include "cli_support.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace tune_sweep_cli_test {

namespace fs = std::filesystem;
using cli_testing::slurp;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;

// tuning_fixtures.h's first-order loop, "loop", over 10 s: the ISE of "e" is
// (1 + K^2) / (2 K), minimal (1) at K = 1.
const std::string kLoop = testing::first_order_loop_xml("loop", "10", "1e-2");

class TuneSweepCli : public cli_testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    loop_ = path("loop.xml").string();
    std::ofstream(loop_) << kLoop;
  }

  std::string loop_;
};

TEST_F(TuneSweepCli, BadOptionTextsAndUnknownNamesExit2NamingTheOption) {
  const std::string out = path("never.csv");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  std::vector<Case> cases{
      {{"tune", loop_, "--objective", "ise", "--vary", "K=10"}, "error: --vary 'K=10': expected NAME=LO:HI[:START]"},
      {{"tune", loop_, "--objective", "ise", "--vary", "K=5:1"}, "error: --vary 'K=5:1': LO must be less than HI"},
      {{"tune", loop_, "--objective", "ise", "--vary", "K=0:1:2"}, "error: --vary 'K=0:1:2': START must lie in [LO, HI]"},
      {{"tune", loop_, "--objective", "ise", "--vary", "K=a:1"}, "error: --vary 'K=a:1': unknown name 'a'"},
      {{"tune", loop_, "--objective", "ise", "--vary", "Q=0:1"}, "error: --vary 'Q=0:1': " + loop_ + ": diagram 'loop' has no parameter 'Q'"},
      {{"tune", loop_, "--objective", "ise", "--vary", "KK=0:1"},
       "has no parameter 'KK'; did you mean 'K'? (parameters: K, x0)"},
      {{"sweep", loop_, "--grid", "x=1,2", "--out", out}, "has no parameter 'x'; did you mean 'x0'?"},
      {{"tune", loop_, "--objective", "isee", "--vary", "K=0.1:10"}, "error: --objective: unknown objective 'isee'"},
      {{"tune", loop_, "--objective", "ise", "--vary", "K=0.1:10", "--experiment", "x0"},
       "error: --experiment 'x0': 'x0' is neither NAME=VALUE nor KEY:VALUE"},
      {{"tune", loop_, "--objective", "ise", "--vary", "K=0.1:10", "--experiment", "Q=1"},
       "error: --experiment 'Q=1': " + loop_ + ": diagram 'loop' has no parameter 'Q'"},
      {{"tune", loop_, "--objective", "ise", "--vary", "K=0.1:10", "--experiment", "x0=2; weight:-1"},
       "error: --experiment 'x0=2; weight:-1': weight must be >= 0"},
      {{"tune", loop_, "--objective", "ise", "--vary", "K=0.1:10", "--error", "err"},
       "needs a logged column 'err'"},
      {{"sweep", loop_, "--grid", "K", "--out", out}, "error: --grid 'K': expected NAME=V1,V2,..."},
      {{"sweep", loop_, "--grid", "K=1,(2", "--out", out}, "error: --grid 'K=1,(2': cannot evaluate"},
      {{"sweep", loop_, "--grid", "Q=1,2", "--out", out}, "error: --grid 'Q=1,2': " + loop_ + ": diagram 'loop' has no parameter 'Q'"},
      {{"sweep", loop_, "--grid", "K=1,2", "--grid", "K=3", "--out", out}, "error: --grid 'K=3': K is swept twice"},
      {{"sweep", loop_, "--monte-carlo", "3", "--dist", "K=gauss(1,2)", "--out", out},
       "error: --dist 'K=gauss(1,2)': unknown distribution 'gauss' (normal, uniform)"},
      {{"sweep", loop_, "--monte-carlo", "3", "--dist", "K=normal(1)", "--out", out},
       "error: --dist 'K=normal(1)': normal takes two numbers"},
      {{"sweep", loop_, "--monte-carlo", "3", "--dist", "K=uniform(2,1)", "--out", out},
       "error: --dist 'K=uniform(2,1)': LO must be less than HI"},
      {{"sweep", loop_, "--monte-carlo", "3", "--dist", "K=normal(1,-1)", "--out", out},
       "error: --dist 'K=normal(1,-1)': SIGMA must be >= 0"},
      {{"sweep", loop_, "--monte-carlo", "3", "--dist", "Q=normal(1,2)", "--out", out},
       "error: --dist 'Q=normal(1,2)': " + loop_ + ": diagram 'loop' has no parameter 'Q'"},
      {{"sweep", loop_, "--dist", "K=normal(1,2)", "--out", out},
       "error: --dist 'K=normal(1,2)': give the number of samples with --monte-carlo N"},
      {{"sweep", loop_, "--monte-carlo", "3", "--out", out}, "error: --monte-carlo 3: give the distributions"},
      {{"sweep", loop_, "--grid", "K=1,2", "--seed", "3", "--out", out}, "error: --seed: only Monte Carlo"},
      {{"sweep", loop_, "--grid", "K=1,2", "--metrics", "stepp", "--out", out}, "error: --metrics: unknown metric set 'stepp' (step, tracking, travel)"},
      {{"sweep", loop_, "--grid", "K=1,2", "--metrics", "step", "--signal", "y", "--out", out},
       "error: --metrics step needs a logged column 'y'"},
  };
  for (const auto& c : cases) {
    Result r = run(c.args);
    std::string cmd;
    for (const auto& a : c.args) cmd += a + " ";
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << cmd;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TuneSweepCli, TuneFindsTheOptimumAndRunLoadsItsParameterFile) {
  std::string params = path("gains.xml"), json = path("tune.json");
  Result r = run({"tune", loop_, "--vary", "K=0.1:10", "--objective", "ise", "--max-evals", "40", "--xtol", "1e-6",
                  "--out", params, "--json", json});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, ContainsRegex("K = 3 -> (0\\.999|1\\.000?)"));
  EXPECT_THAT(r.err, HasSubstr("tune: eval 1/40 [start] J = 1.66"));  // plain progress lines off a terminal
  auto j = nlohmann::json::parse(slurp(json));
  EXPECT_NEAR(j["parameters"]["K"]["best"].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(j["best_value"].get<double>(), 1.0, 1e-4);  // trapezoid error (2 K h)^2 / 12 on the 10 ms grid
  blocksim::ParameterFile f = blocksim::read_parameter_file(params);
  ASSERT_EQ(f.entries.size(), 1u);
  EXPECT_EQ(f.entries[0].name, "K");
  EXPECT_EQ(f.entries[0].unit, "1/s");
  EXPECT_NEAR(std::stod(f.entries[0].value), 1.0, 1e-3);

  // run --params loads it; --set still wins over it.
  Result loaded = run({"run", loop_, "--params", params, "--json", path("run.json"), "--out", path("run.csv"), "-q"});
  ASSERT_EQ(loaded.code, 0) << loaded.err;
  auto summary = nlohmann::json::parse(slurp(path("run.json")));
  EXPECT_EQ(summary["parameters"]["K"]["value"].get<double>(), std::stod(f.entries[0].value));
  Result set = run({"run", loop_, "--params", params, "--set", "K=2", "--json", path("run.json"), "--out",
                    path("run.csv"), "-q"});
  ASSERT_EQ(set.code, 0) << set.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(path("run.json")))["parameters"]["K"]["value"].get<double>(), 2.0);
  // check and sweep take it too.
  EXPECT_EQ(run({"check", loop_, "--params", params}).code, 0);
  EXPECT_EQ(run({"sweep", loop_, "--params", params, "--grid", "x0=1,2", "--out", path("s.csv"), "-q"}).code, 0);

  // A parameter file naming an unknown parameter is an input error.
  std::ofstream(path("bad.xml")) << "<parameters><param name=\"Q\" value=\"1\"/></parameters>\n";
  Result bad = run({"run", loop_, "--params", path("bad.xml"), "--out", path("bad.csv")});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("no parameter 'Q'"));
}

TEST_F(TuneSweepCli, TuneCombinesExperimentsWithAGlobalStage) {
  // x0 = 2 weighted 1/4 costs what x0 = 1 does, x0^2 (1 + K^2) / (2 K): the worst
  // case is minimal at K = 1 too.
  Result r = run({"tune", loop_, "--vary", "K=0.1:10:3", "--objective", "ise", "--experiment", "x0=1",
                  "--experiment", "x0=2; weight:0.25", "--combine", "max", "--max-evals", "60", "--xtol", "1e-6",
                  "--global", "direct", "--global-evals", "20"});  // not -q: it prints nothing on success
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, ContainsRegex("K = 3 -> (0\\.999|1\\.000?)"));
  EXPECT_THAT(r.out, HasSubstr("direct then bobyqa"));
  EXPECT_THAT(r.out, HasSubstr("loop(x0=2) (ise, 0.25): 6.66867 -> 4.000"));  // unweighted
}

// e = (a - 1/2)^2 + 1/sqrt(1 - a) is not finite for a >= 1: those runs fail. The
// minimum of its ISE over 1 s is at a = 0.1696 (2 (a - 1/2) + (1 - a)^(-3/2) / 2 = 0).
TEST_F(TuneSweepCli, FailedSimulationsScoreAsInfeasibleAndTheTuningGoesOn) {
  std::string d = path("fails.xml");
  std::ofstream(d) << R"xml(<diagram name="fails">
  <parameters><param name="a" value="0"/></parameters>
  <block type="Constant" name="c" value="a"/>
  <block type="Fcn" name="f" expr="(u - 0.5)*(u - 0.5) + 1/sqrt(1 - u)"/>
  <block type="Integrator" name="i"/>
  <connect from="c" to="f"/>
  <connect from="f" to="i"/>
  <log signal="f" as="e"/>
  <simulation t_end="1" output_interval="0.01"/>
</diagram>
)xml";
  Result r = run({"tune", d, "--vary", "a=0:2:0.5", "--objective", "ise", "--global", "direct", "--max-evals", "80",
                  "--xtol", "1e-7", "--json", path("fails.json")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("J = infeasible (solver failed at t = 0"));
  auto j = nlohmann::json::parse(slurp(path("fails.json")));
  EXPECT_GT(j["infeasible"].get<int>(), 0);
  EXPECT_NEAR(j["parameters"]["a"]["best"].get<double>(), 0.1696, 1e-3);
}

TEST_F(TuneSweepCli, SweepCsvIsTheSameForOneAndTwoJobsAndRepeatsWithASeed) {
  std::vector<std::string> args{"sweep", loop_, "--grid", "K=0.5,1,2,4", "--monte-carlo", "3", "--dist",
                                "x0=uniform(0.5,1.5)", "--seed", "11", "--metrics", "tracking", "-q"};
  auto with = [&](const std::vector<std::string>& extra) { return cli_testing::with_args(args, extra); };
  ASSERT_EQ(run(with({"--jobs", "1", "--out", path("one.csv")})).code, 0);
  ASSERT_EQ(run(with({"--jobs", "2", "--out", path("two.csv")})).code, 0);
  ASSERT_EQ(run(with({"--jobs", "2", "--out", path("again.csv")})).code, 0);
  std::string one = slurp(path("one.csv"));
  EXPECT_EQ(one, slurp(path("two.csv")));
  EXPECT_EQ(one, slurp(path("again.csv")));
  std::stringstream lines(one);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header, "run,K,x0,status,error,rmse,ise,iae,itae,steps,rhs_evals,jac_evals,error_test_failures,"
                    "nonlinear_failures,restarts");
  int rows = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.rfind(std::to_string(rows) + ",", 0), 0u) << line;
    EXPECT_THAT(line, HasSubstr(",ok,,"));
    ++rows;
  }
  EXPECT_EQ(rows, 12);
  // Another seed, other samples.
  std::vector<std::string> other = with({"--out", path("other.csv")});
  other[9] = "12";
  ASSERT_EQ(run(other).code, 0);
  EXPECT_NE(slurp(path("other.csv")), one);
}

TEST_F(TuneSweepCli, AFailedSweepRunIsARowNotACrash) {
  Result r = run({"sweep", loop_, "--grid", "x0=1,nan_value,2", "--out", path("f.csv")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("3 runs (2 ok, 0 solver failures, 1 bad input)"));
  EXPECT_THAT(r.out, HasSubstr("run 1: error: "));
  std::string csv = slurp(path("f.csv"));
  EXPECT_THAT(csv, HasSubstr("\n1,nan_value,error,"));
  EXPECT_THAT(csv, HasSubstr("unknown name 'nan_value'"));
}

// The gains `tune --out` wrote for the paper's procedure load into the diagrams they
// are for, and differ from Table 1.
TEST(TunedGains, ShippedFilesLoadIntoTheirDiagramsAndDifferFromTableOne) {
  blocksim::paper::Options o;
  o.diagram_dir = BLOCKSIM_SOURCE_DIR "/diagrams";
  blocksim::paper::use_tuned_gains(o);
  for (const auto& [overrides, diagrams] :
       {std::pair{o.cascade_gain_overrides, std::vector<std::string>{"closed_loop_cascade", "tracking_cascade"}},
        std::pair{o.pid_gain_overrides, std::vector<std::string>{"closed_loop_pid", "tracking_pid"}}}) {
    ASSERT_EQ(overrides.size(), 3u);
    for (const auto& d : diagrams) {
      auto t = blocksim::DiagramTemplate::load(o.diagram_dir + "/" + d + ".xml");
      EXPECT_NO_THROW(t->instantiate(overrides)) << d;
      EXPECT_NE(t->parameter_value("Kp", overrides), 126.82) << d;
    }
  }
}

TEST(TunedGains, ComparisonPrintsBothGainsSideBySide) {
  using namespace blocksim::paper;
  Study p, t;
  blocksim::metrics::StepMetrics m;
  m.rise_time = 0.2;
  m.overshoot_percent = 15;
  p.table2 = {{2.5, "cascade", m}};
  m.overshoot_percent = 5;
  t.table2 = {{2.5, "cascade", m}};
  p.table3 = {{2.5, 0.5, 5.866, 12.644}};
  t.table3 = {{2.5, 0.5, 5.1, 11.0}};
  std::ostringstream out;
  print_comparison(out, p, t);
  EXPECT_THAT(out.str(), HasSubstr("  2.5      cascade     paper          0.200        not settled          15.00"));
  EXPECT_THAT(out.str(), HasSubstr("  2.5      cascade     tuned          0.200        not settled           5.00"));
  EXPECT_THAT(out.str(), HasSubstr("  2.5      0.5       5.866    5.100    12.644   11.000"));
}

}  // namespace
}  // namespace blocksim
