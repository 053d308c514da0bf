// Issue 16's items 5 and 6 through the real `blocksim`: metrics of a step that is not
// at t = 0 (found in the reference, or given), and no silent surprises: "did you
// mean" for every misspelt name, widths traced to the block that set them, the
// parameter that sets a Sum's or Product's input count, algebraic loops named in
// the summary, tune's parameters that finish on a bound, --quiet on every command.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "cli_support.h"

namespace blocksim {
namespace diagnostics_cli_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A unit step at 0.5 s into 1 / (tau s + 1), tau = 0.25 s; logs the step as `ref`
// and the response as `y` (and `extra_logs`).
std::string delayed_step_diagram(const std::string& extra_logs = "") {
  return R"(<diagram name="delayed" version="1">
  <parameters><param name="tau" value="0.25"/></parameters>
  <block type="Step" name="u" time="0.5" final="1"/>
  <block type="TransferFunction" name="lag" num="1" den="tau, 1"/>
  <connect from="u" to="lag"/>
  <log signal="u" as="ref"/>
  <log signal="lag" as="y"/>
)" + extra_logs + R"(  <simulation t_end="4" output_interval="1e-3" rtol="1e-9"/>
</diagram>
)";
}

class DiagnosticsCli : public cli_testing::CliTest {
 protected:
  nlohmann::json run_metrics(const std::vector<std::string>& extra, std::string* out = nullptr) {
    write_file(path("d.xml"), delayed_step_diagram());
    std::vector<std::string> args{"run", path("d.xml").string(), "--out", path("d.csv").string(), "--json",
                                  path("d.json").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    if (out) *out = r.out;
    return nlohmann::json::parse(cli_testing::slurp(path("d.json")))["metrics"];
  }
};

const double kTau = 0.25;

// Issue 16 item 5: the step at 0.5 s is found in `ref`, the only column that reads as
// a reference, and `y` is the only other column; every time is from the step.
TEST_F(DiagnosticsCli, StepMetricsOfADelayedStepAreFromTheStep) {
  std::string out;
  const nlohmann::json m = run_metrics({"--metrics", "step"}, &out);
  EXPECT_THAT(out, HasSubstr("metrics (step, y vs ref, from the step at 0.5 s): "));
  EXPECT_EQ(m["signal"], "y");
  EXPECT_EQ(m["reference"], "ref");
  EXPECT_EQ(m["step_time_s"], 0.5);
  EXPECT_EQ(m["step_from"], "reference");
  // Exact: rise ln(9) tau = 0.5493 s, settling -ln(0.02) tau = 0.9780 s (1 ms grid,
  // linear interpolation: within 1e-4 s).
  EXPECT_NEAR(m["rise_time_s"].get<double>(), std::log(9.0) * kTau, 1e-4);
  EXPECT_NEAR(m["settling_time_s"].get<double>(), -std::log(0.02) * kTau, 1e-4);
  EXPECT_NEAR(m["peak_time_s"].get<double>(), 4.0 - 0.5, 1e-9);
  EXPECT_NEAR(m["overshoot_percent"].get<double>(), 0.0, 1e-6);
}

TEST_F(DiagnosticsCli, TrackingItaeIsWeightedFromTheStep) {
  const nlohmann::json m = run_metrics({"--metrics", "tracking"});
  // e = exp(-s / tau) for s = t - 0.5 in [0, 3.5]: ITAE = tau^2 (1 - (1 + S/tau) e^(-S/tau)).
  const double span = 3.5, decay = std::exp(-span / kTau);
  EXPECT_NEAR(m["itae"].get<double>(), kTau * kTau * (1 - (1 + span / kTau) * decay), 1e-6);
  EXPECT_NEAR(m["iae"].get<double>(), kTau * (1 - decay), 1e-6);
}

TEST_F(DiagnosticsCli, StepMetricsAgainstAConstantFromAGivenStepTime) {
  std::string out;
  const nlohmann::json m =
      run_metrics({"--metrics", "step", "--signal", "y", "--ref-value", "1", "--step-time", "0.5"}, &out);
  EXPECT_THAT(out, HasSubstr("metrics (step, y vs 1 (constant), from the step at 0.5 s): "));
  EXPECT_TRUE(m["reference"].is_null());
  EXPECT_EQ(m["ref_value"], 1.0);
  EXPECT_EQ(m["step_from"], "given");
  EXPECT_NEAR(m["settling_time_s"].get<double>(), -std::log(0.02) * kTau, 1e-4);
}

// A long run (over the 100,000 rows --metrics keeps) whose reference steps at 0.5 s
// and again at 2 s: the step figures need the rows it did not keep, which is known
// only after the solve, so the run's outputs are written and the exit code says the
// metrics were not measured.
TEST_F(DiagnosticsCli, MetricsALongRunCannotStreamLeaveItsOutputsWritten) {
  write_file(path("twice.xml"), R"(<diagram name="twice" version="1">
  <block type="Step" name="a" time="0.5" final="1"/>
  <block type="Step" name="b" time="2" final="1"/>
  <block type="Sum" name="ref" signs="++"/>
  <block type="TransferFunction" name="lag" num="1" den="0.25, 1"/>
  <connect from="a" to="ref.in1"/>
  <connect from="b" to="ref.in2"/>
  <connect from="ref" to="lag"/>
  <log signal="ref" as="ref"/>
  <log signal="lag" as="y"/>
  <simulation t_end="4" output_interval="3e-5"/>
</diagram>
)");
  const auto r = run({"run", path("twice.xml").string(), "--metrics", "step", "--out", path("t.csv").string(),
                      "--json", path("t.json").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("leaves the value it steps to later on"));
  EXPECT_THAT(r.err, HasSubstr("the run's outputs are written: " + path("t.csv").string()));
  std::ifstream csv(path("t.csv"));
  std::string line;
  std::string last;
  std::size_t lines = 0;
  for (; std::getline(csv, line); ++lines) last = line;
  EXPECT_GT(lines, 133000u);  // the header and every row, t = 0 .. 4 s every 30 us
  EXPECT_EQ(std::stod(last.substr(0, last.find(','))), 4.0);  // to the end of the run
  const nlohmann::json j = nlohmann::json::parse(cli_testing::slurp(path("t.json")));
  EXPECT_THAT(j["metrics"]["error"].get<std::string>(), HasSubstr("leaves the value it steps to later on"));
}

// A bad-input case: its arguments (inputs written into the folder), the message, and
// exit code 2 with nothing written.
struct Case {
  std::string name;
  std::function<std::vector<std::string>(const fs::path& dir)> setup;
  std::string message;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

// `run` of a diagram made of `body` (blocks, connections, logs) with parameter Kp = 2.
std::vector<std::string> run_body(const fs::path& dir, const std::string& body, std::vector<std::string> extra = {}) {
  write_file(dir / "d.xml", "<diagram name=\"d\" version=\"1\">\n  <parameters><param name=\"Kp\" value=\"2\"/></parameters>\n" +
                                body + "  <simulation t_end=\"1\"/>\n</diagram>\n");
  std::vector<std::string> args{"run", (dir / "d.xml").string(), "--out", (dir / "out.csv").string(), "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

const std::string kStepIntoLag = R"(  <block type="Step" name="u" time="0.1"/>
  <block type="TransferFunction" name="lag" num="1" den="0.5, 1"/>
  <connect from="u" to="lag"/>
)";

// Subsystem s1 (parameter J) holding subsystem motor (parameter b).
const std::string kNestedSubsystems = R"(  <define name="Motor"><parameters><param name="b" value="0.1"/></parameters>
    <inport name="u"/><block type="Gain" name="g" K="b"/><connect from="u" to="g"/><outport name="y" from="g"/></define>
  <define name="Servo"><parameters><param name="J" value="0.01"/></parameters>
    <inport name="u"/><subsystem type="Motor" name="motor"/><connect from="u" to="motor.u"/>
    <outport name="y" from="motor.y"/></define>
  <block type="Constant" name="c" value="1"/>
  <subsystem type="Servo" name="s1"/>
  <connect from="c" to="s1.u"/>
  <log signal="s1.y" as="y"/>
)";

std::vector<Case> cases() {
  return {
      {"log_signal_misspelt", [](const fs::path& d) { return run_body(d, kStepIntoLag + "  <log signal=\"lagg\" as=\"y\"/>\n"); },
       "d.xml:6: error: no block, subsystem or port named 'lagg' in diagram 'd'; did you mean 'lag'?"},
      {"block_parameter_misspelt",
       [](const fs::path& d) { return run_body(d, kStepIntoLag + "  <block type=\"Gain\" name=\"g\" Kk=\"1\"/>\n"); },
       "d.xml:6: error: block 'g' (Gain): unknown parameter 'Kk'; did you mean 'K'? (parameters: K)"},
      {"name_in_a_block_expression_misspelt",
       [](const fs::path& d) { return run_body(d, kStepIntoLag + "  <block type=\"Gain\" name=\"g\" K=\"2*Kq\"/>\n"); },
       "block 'g' (Gain): parameter 'K': unknown name 'Kq' in '2*Kq'; did you mean 'Kp'?"},
      {"name_in_an_fcn_expression_misspelt",
       [](const fs::path& d) { return run_body(d, kStepIntoLag + "  <block type=\"Fcn\" name=\"f\" expr=\"Kq*u\"/>\n"); },
       "unknown name 'Kq' (it may use u, u1, in1, pi, e and the parameters in scope); did you mean 'Kp'?"},
      {"name_in_a_set_value_misspelt", [](const fs::path& d) { return run_body(d, kStepIntoLag, {"--set", "Kp=3*Kpp"}); },
       "parameter 'Kp' in diagram 'd' (set by --set): unknown name 'Kpp' in '3*Kpp'; did you mean 'Kp'?"},
      {"nested_set_path_one_level_short",
       [](const fs::path& d) { return run_body(d, kNestedSubsystems, {"--set", "s1/b=1"}); },
       "--set s1/b: subsystem 's1' (Servo) has no parameter 'b'; did you mean 's1/motor/b'?"},
      {"width_traced_to_the_block_that_set_it",
       [](const fs::path& d) {
         return run_body(d, R"(  <block type="Constant" name="c" value="1, 2, 3"/>
  <block type="Gain" name="g" K="2"/>
  <block type="TransferFunction" name="lag" num="1" den="0.5, 1"/>
  <connect from="c" to="g"/>
  <connect from="g" to="lag"/>
  <log signal="lag" as="y"/>
)");
       },
       "width mismatch: 'g.y' has width 3 (set by block 'c' (Constant) (line 3), passed on by 'g') but input 'lag.u' "
       "takes width 1 (set by block 'lag' (TransferFunction) (line 5))"},
      {"sum_with_more_wires_than_signs",
       [](const fs::path& d) {
         return run_body(d, R"(  <block type="Constant" name="a" value="1"/>
  <block type="Sum" name="s" signs="+-"/>
  <connect from="a" to="s.in1"/>
  <connect from="a" to="s.in2"/>
  <connect from="a" to="s.in3"/>
  <log signal="s" as="y"/>
)");
       },
       "d.xml:7: error: block 's' (Sum) has no input port 'in3' (inputs: in1, in2; parameter 'signs' sets how many inputs "
       "there are)"},
      {"product_with_fewer_wires_than_ops",
       [](const fs::path& d) {
         return run_body(d, R"(  <block type="Constant" name="a" value="1"/>
  <block type="Product" name="p" ops="**/"/>
  <connect from="a" to="p.in1"/>
  <connect from="a" to="p.in2"/>
  <log signal="p" as="y"/>
)");
       },
       "input 'p.in3' of block 'p' (Product) is not connected; connect it or feed it a Constant; parameter 'ops' sets "
       "how many inputs there are"},
      {"metrics_without_a_reference",
       [](const fs::path& d) {
         return run_body(d, kStepIntoLag + "  <log signal=\"u\" as=\"u\"/>\n  <log signal=\"lag\" as=\"y\"/>\n",
                         {"--metrics", "step"});
       },
       "--metrics step: the step metrics need a reference, and no logged column reads as one (named ref, setpoint, "
       "NAME_ref or ref_NAME; columns: time, u, y): name the reference column or give a constant reference value "
       "(choose with --signal, --ref, --ref-value, --step-time)"},
      {"metrics_with_several_signals",
       [](const fs::path& d) {
         return run_body(d, kStepIntoLag + "  <log signal=\"u\" as=\"ref\"/>\n  <log signal=\"lag\" as=\"y\"/>\n"
                                           "  <log signal=\"lag\" as=\"y2\"/>\n",
                         {"--metrics", "step"});
       },
       "it could be any of 'y', 'y2': name the signal column"},
      {"metrics_step_time_outside_the_run",
       [](const fs::path& d) {
         return run_body(d, kStepIntoLag + "  <log signal=\"lag\" as=\"y\"/>\n",
                         {"--metrics", "step", "--ref-value", "1", "--step-time", "5"});
       },
       "--metrics step: the step time 5 s is outside the record [0, 1) s"},
  };
}

class Diagnostics : public cli_testing::CliTest, public ::testing::WithParamInterface<Case> {};

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST_P(Diagnostics, RefusedWithTheMessageAndNothingWritten) {
  const Case& c = GetParam();
  const std::vector<std::string> args = c.setup(dir_);
  const std::set<std::string> before = listing(dir_);
  const auto r = run(args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.message));
  EXPECT_EQ(listing(dir_), before) << "bad input writes nothing";
}

INSTANTIATE_TEST_SUITE_P(Issue16, Diagnostics, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

// c - 0.5 s = s: the Sum's output feeds back through the Gain in the same instant.
const char* kLoopDiagram = R"(<diagram name="loop" version="1">
  <block type="Constant" name="c" value="1"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Gain" name="g" K="0.5"/>
  <block type="Integrator" name="x"/>
  <connect from="c" to="s.in1"/>
  <connect from="g" to="s.in2"/>
  <connect from="s" to="g"/>
  <connect from="s" to="x"/>
  <log signal="x" as="x"/>
  <simulation t_end="1" output_interval="0.1"/>
</diagram>
)";

TEST_F(DiagnosticsCli, TheSummaryNamesTheAlgebraicLoopItsSolverSettles) {
  write_file(path("loop.xml"), kLoopDiagram);
  const auto r = run({"run", path("loop.xml").string(), "--out", path("loop.csv").string(), "--json",
                      path("loop.json").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("  warning: 1 algebraic loop, solved by ida at every step:\n"
                               "    algebraic loop through "));
  EXPECT_THAT(r.out, HasSubstr("s.y"));
  const auto j = nlohmann::json::parse(cli_testing::slurp(path("loop.json")));
  ASSERT_EQ(j["algebraic_loops"].size(), 1u);
  EXPECT_THAT(j["algebraic_loops"][0].get<std::string>(), HasSubstr("(tearing "));
  // x' = s = 1 / 1.5: the loop was solved, not guessed.
  EXPECT_THAT(cli_testing::slurp(path("loop.csv")), HasSubstr("\n1,0.66666"));
}

TEST_F(DiagnosticsCli, TuneFlagsAParameterThatFinishesOnItsBound) {
  // y = K (1 - exp(-t / 0.5)) after a unit step; ISE of 1 - y is least near K = 1,
  // outside the range [0.1, 0.5]: the best is the upper bound.
  write_file(path("gain.xml"), R"(<diagram name="gain" version="1">
  <parameters><param name="K" value="0.2"/></parameters>
  <block type="Step" name="u" time="0"/>
  <block type="TransferFunction" name="lag" num="K" den="0.5, 1"/>
  <block type="Sum" name="e" signs="+-"/>
  <connect from="u" to="lag"/>
  <connect from="u" to="e.in1"/>
  <connect from="lag" to="e.in2"/>
  <log signal="e" as="e"/>
  <simulation t_end="3" output_interval="0.01"/>
</diagram>
)");
  const auto r = run({"tune", path("gain.xml").string(), "--vary", "K=0.1:0.5", "--objective", "ise", "--max-evals",
                      "30", "--json", path("t.json").string(), "-j", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("[0.1, 0.5]   <- on its upper bound"));
  EXPECT_THAT(r.err, HasSubstr("warning: K = 0.5 finished on its upper bound (range [0.1, 0.5]): the best value may "
                               "lie outside it; widen the range with --vary"));
  const auto j = nlohmann::json::parse(cli_testing::slurp(path("t.json")));
  EXPECT_EQ(j["parameters"]["K"]["at_bound"], "upper");
  // Inside the range: no flag.
  const auto inside = run({"tune", path("gain.xml").string(), "--vary", "K=0.1:3", "--objective", "ise",
                           "--max-evals", "40", "-j", "1", "-q"});
  ASSERT_EQ(inside.code, 0) << inside.err;
  EXPECT_EQ(inside.out, "");
  EXPECT_EQ(inside.err, "");
}

// Every command that reports on success prints nothing with --quiet.
TEST_F(DiagnosticsCli, QuietPrintsNothingOnSuccessForEveryCommand) {
  write_file(path("d.xml"), delayed_step_diagram());
  const std::string d = path("d.xml").string();
  const std::vector<std::vector<std::string>> commands{
      {"run", d, "--out", path("r.csv").string(), "--metrics", "step"},
      {"check", d},
      {"sweep", d, "--grid", "tau=0.2,0.3", "--out", path("s.csv").string(), "--metrics", "step"},
      {"tune", d, "--vary", "tau=0.2:0.3", "--objective", "step-spec", "--signal", "y", "--ref", "ref", "--max-evals",
       "4"},
      {"new-block", "QuietBlock", "--dir", path("nb").string()},
  };
  for (auto args : commands) {
    args.push_back("--quiet");
    const auto r = run(args);
    EXPECT_EQ(r.code, 0) << args[0] << ": " << r.err;
    EXPECT_EQ(r.out, "") << args[0];
    EXPECT_EQ(r.err, "") << args[0];
  }
}

}  // namespace
}  // namespace blocksim
