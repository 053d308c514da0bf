// Issue 17's classes of bad input, one case each, run through the real `blocksim`:
// deep recursion, unbounded loops and memory, unchecked numbers, outputs that are
// not regular files. Every input is generated here (no megabyte files checked in).
// Each case asserts the exit code, the message, that no output appeared, and that it
// finished within seconds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "cli_support.h"

namespace blocksim {
namespace reliability_cli_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

std::string lag_diagram(const std::string& simulation = R"(t_end="1" output_interval="0.01")",
                        const std::string& extra = "") {
  return R"(<diagram name="lag" version="1">
  <parameters><param name="K" value="2"/><param name="tau" value="0.5"/></parameters>
  <block type="Step" name="u" time="0.1" final="1"/>
  <block type="TransferFunction" name="lag" num="K" den="tau, 1"/>
  <connect from="u" to="lag"/>
  <log signal="lag" as="y"/>
)" + extra + "  <simulation " + simulation + "/>\n</diagram>\n";
}

// Parameters p0 = 1, p1 = p0 + 1, ...: each evaluation recurses into the one before.
std::string parameter_chain(int n) {
  std::string params = "<param name=\"p0\" value=\"1\"/>";
  for (int i = 1; i < n; ++i)
    params += "<param name=\"p" + std::to_string(i) + "\" value=\"p" + std::to_string(i - 1) + " + 1\"/>\n";
  return "<diagram name=\"chain\"><parameters>" + params + "</parameters>\n<block type=\"Constant\" name=\"c\" value=\"p" +
         std::to_string(n - 1) + "\"/><log signal=\"c\" as=\"c\"/><simulation t_end=\"1\"/></diagram>\n";
}

// Subsystem type T<i> holds one instance of T<i-1>: nesting n deep.
std::string nested_subsystems(int n) {
  std::string defs = "<define name=\"T0\"><inport name=\"u\"/><block type=\"Gain\" name=\"g\" K=\"1\"/>"
                     "<connect from=\"u\" to=\"g\"/><outport name=\"y\" from=\"g\"/></define>\n";
  for (int i = 1; i < n; ++i)
    defs += "<define name=\"T" + std::to_string(i) + "\"><inport name=\"u\"/><subsystem type=\"T" +
            std::to_string(i - 1) + "\" name=\"s\"/><connect from=\"u\" to=\"s.u\"/><outport name=\"y\" from=\"s.y\"/></define>\n";
  return "<diagram name=\"deep\">" + defs + "<block type=\"Constant\" name=\"c\" value=\"1\"/><subsystem type=\"T" +
         std::to_string(n - 1) + "\" name=\"top\"/><connect from=\"c\" to=\"top.u\"/><log signal=\"top.y\" as=\"y\"/>"
         "<simulation t_end=\"1\"/></diagram>\n";
}

// One algebraic loop made of n small ones: s_i = 1 - 0.1 s_i - 0.1 s_(i+1), a ring.
std::string coupled_loops(int n) {
  std::string x = "<diagram name=\"loops\"><block type=\"Constant\" name=\"c\" value=\"1\"/>\n";
  for (int i = 0; i < n; ++i) {
    const std::string s = "s" + std::to_string(i), g = "g" + std::to_string(i), next = "g" + std::to_string((i + 1) % n);
    x += "<block type=\"Sum\" name=\"" + s + "\" signs=\"+--\"/><block type=\"Gain\" name=\"" + g + "\" K=\"0.1\"/>"
         "<connect from=\"c\" to=\"" + s + ".in1\"/><connect from=\"" + g + "\" to=\"" + s + ".in2\"/><connect from=\"" +
         next + "\" to=\"" + s + ".in3\"/><connect from=\"" + s + "\" to=\"" + g + "\"/>\n";
  }
  return x + "<log signal=\"s0\" as=\"s0\"/><simulation t_end=\"1\" output_interval=\"0.5\"/></diagram>\n";
}

struct Case {
  std::string name;
  // Writes the inputs into the folder and returns the arguments.
  std::function<std::vector<std::string>(const fs::path& dir)> setup;
  int code;
  std::string message;
  // Extra checks on the folder after the run (the outputs' absence is checked for all).
  std::function<void(const fs::path& dir)> after = {};
};

// GoogleTest prints a case by its name (else as the bytes of the struct).
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

// `run` of the lag with these extra arguments; the CSV goes to out.csv unless they
// give --out themselves.
std::vector<std::string> run_lag(const fs::path& dir, const std::string& simulation, std::vector<std::string> extra) {
  write_file(dir / "lag.xml", lag_diagram(simulation));
  std::vector<std::string> args{"run", (dir / "lag.xml").string(), "--quiet"};
  if (std::find(extra.begin(), extra.end(), "--out") == extra.end())
    args.insert(args.end(), {"--out", (dir / "out.csv").string()});
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// `run` of the lag with a parameter file p.xml holding these <param> lines (from line 2).
std::vector<std::string> run_lag_with_params(const fs::path& dir, const std::string& params) {
  write_file(dir / "p.xml", "<parameters diagram=\"lag\">\n  " + params + "\n</parameters>\n");
  return run_lag(dir, R"(t_end="1")", {"--params", (dir / "p.xml").string()});
}

std::vector<std::string> run_xml(const fs::path& dir, const std::string& xml, const std::string& command = "run") {
  write_file(dir / "d.xml", xml);
  if (command == "check") return {"check", (dir / "d.xml").string()};
  return {command, (dir / "d.xml").string(), "--out", (dir / "out.csv").string(), "--quiet"};
}

std::vector<Case> cases() {
  const std::string xml_line = "d.xml:";
  return {
      // Stack overflow classes: depth-limited, with the chain named.
      {"deep_parameter_chain", [](const fs::path& d) { return run_xml(d, parameter_chain(5000)); }, 2,
       "defined through a chain of more than 100 parameters (p4999 -> p4998 -> p4997 -> ... -> "},
      {"deep_subsystems", [](const fs::path& d) { return run_xml(d, nested_subsystems(5000)); }, 2,
       "is nested deeper than 100 levels (T4999 -> ... "},
      {"long_include_chain",
       [](const fs::path& d) {
         for (int i = 0; i < 300; ++i)
           write_file(d / ("lib" + std::to_string(i) + ".xml"),
                      "<library><include file=\"lib" + std::to_string(i + 1) + ".xml\"/></library>\n");
         write_file(d / "lib300.xml", "<library/>\n");
         write_file(d / "d.xml", lag_diagram(R"(t_end="1")", "<include file=\"lib0.xml\"/>\n"));
         return std::vector<std::string>{"run", (d / "d.xml").string(), "--out", (d / "out.csv").string()};
       },
       2, "includes nested deeper than 50 files"},
      {"fifo_include",
       [](const fs::path& d) {
         ::mkfifo((d / "pipe.xml").c_str(), 0644);
         return run_xml(d, lag_diagram(R"(t_end="1")", "<include file=\"pipe.xml\"/>\n"));
       },
       2, "pipe.xml': not a regular file"},
      // Hangs and runaway memory.
      {"nan_output_time_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" output_times="0, 0/0, 1")")); },
       2, xml_line + "7: error: <simulation> output_times: must be a number"},
      {"nan_output_time_cli", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--output-times", "0,0/0,1"}); }, 2,
       "--output-times: '0,0/0,1' holds a value that is not finite"},
      {"sample_time_1e_300",
       [](const fs::path& d) {
         return run_xml(d, lag_diagram(R"(t_end="1")", "<block type=\"UnitDelay\" name=\"z\" Ts=\"1e-300\"/><connect from=\"lag\" to=\"z\"/>\n"));
       },
       2, "parameter 'Ts' must be in [1e-09, 1e+09], got 1e-300"},
      {"sample_hits_unbounded",
       [](const fs::path& d) {
         return run_xml(d, lag_diagram(R"(t_end="1000")", "<block type=\"ZeroOrderHold\" name=\"z\" Ts=\"1e-8\"/><connect from=\"lag\" to=\"z\"/>\n"));
       },
       2, "block 'z': sample time 1e-08 s gives 1e+11 sample hits over 1000 s, more than 1e+08"},
      {"mux_1e9_inputs", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1")", "<block type=\"Mux\" name=\"m\" inputs=\"1e9\"/>\n")); },
       2, "parameter 'inputs' must be between 1 and 10000 ports, got 1e+09"},
      {"fcn_1e9_inputs",
       [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1")", "<block type=\"Fcn\" name=\"f\" expr=\"u1\" inputs=\"1000000000\"/>\n")); },
       2, "parameter 'inputs' must be between 1 and 10000 ports"},
      {"name_of_20000_letters",
       [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--set", std::string(20000, 'K') + "=1"}); }, 2,
       "has no parameter 'KKKK"},
      // Names were checked with std::regex, which recursed once per character: a
      // block name of 300,000 characters overflowed the stack (exit 139).
      {"block_name_of_300000_characters",
       [](const fs::path& d) {
         return run_xml(d, lag_diagram(R"(t_end="1")", "<block type=\"Gain\" name=\"9" + std::string(300000, 'a') + "\"/>\n"));
       },
       2, "invalid name '9aaaa"},
      {"monte_carlo_1e8",
       [](const fs::path& d) {
         write_file(d / "lag.xml", lag_diagram());
         return std::vector<std::string>{"sweep", (d / "lag.xml").string(), "--monte-carlo", "100000000", "--dist",
                                         "K=uniform(0,1)", "--out", (d / "out.csv").string()};
       },
       2, "--monte-carlo: Value 100000000 not in range 0 to 1000000"},
      {"grid_times_samples_too_many",
       [](const fs::path& d) {
         write_file(d / "lag.xml", lag_diagram());
         return std::vector<std::string>{"sweep", (d / "lag.xml").string(), "--monte-carlo", "1000000", "--dist",
                                         "K=uniform(0,1)", "--grid", "tau=0.1,0.2", "--out", (d / "out.csv").string()};
       },
       2, "the sweep plans 2e+06 runs"},
      // Exit 0 with a wrong answer.
      {"rk4_tiny_step", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--solver", "rk4", "--fixed-step", "1e-300"}); }, 2,
       "fixed_step: rk4 step 1e-300 s gives 1e+300 steps"},
      {"tune_range_overflows",
       [](const fs::path& d) {
         write_file(d / "lag.xml", lag_diagram());
         return std::vector<std::string>{"tune", (d / "lag.xml").string(), "--vary", "K=-1e308:1e308", "--objective", "ise",
                                         "--error", "y", "--json", (d / "out.json").string()};
       },
       2, "HI - LO overflows"},
      {"sweep_distribution_overflows",
       [](const fs::path& d) {
         write_file(d / "lag.xml", lag_diagram());
         return std::vector<std::string>{"sweep", (d / "lag.xml").string(), "--monte-carlo", "4", "--dist",
                                         "K=uniform(-1e308,1e308)", "--out", (d / "out.csv").string()};
       },
       2, "HI - LO overflows"},
      // Unchecked simulation numbers: FILE:LINE from the XML, the option from the CLI.
      {"negative_rtol_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" rtol="-1e-6")")); }, 2,
       xml_line + "7: error: <simulation> rtol must be a number in [1e-15, 1], got -1e-06"},
      {"zero_rtol_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" rtol="0")")); }, 2,
       xml_line + "7: error: <simulation> rtol must be"},
      {"negative_atol_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" atol="-1")")); }, 2,
       xml_line + "7: error: <simulation> atol must be"},
      {"negative_max_step_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" max_step="-0.1")")); }, 2,
       xml_line + "7: error: <simulation> max_step must be"},
      {"nan_max_steps_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" max_steps="0/0")")); }, 2,
       xml_line + "7: error: <simulation> max_steps must be a whole number in [1, 1e+09], got"},
      {"output_time_outside_span_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" output_times="0, 2")")); },
       2, xml_line + "7: error: <simulation> output_times: output time 2 is outside [0, 1]"},
      {"unknown_solver_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1" solver="rk5")")); }, 2,
       xml_line + "7: error: <simulation> solver: unknown solver 'rk5' (solvers: auto, "},
      {"rk4_step_count_xml", [](const fs::path& d) { return run_xml(d, lag_diagram(R"(t_end="1e6" output_interval="1" solver="rk4" fixed_step="1e-6")")); },
       2, xml_line + "7: error: <simulation> fixed_step: rk4 step 1e-06 s gives 1e+12 steps"},
      {"rtol_nan_cli", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--rtol", "nan"}); }, 2, "--rtol: must be a number in [1e-15, 1]"},
      {"atol_nan_cli", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--atol", "nan"}); }, 2, "--atol: must be a number"},
      {"max_step_nan_cli", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--max-step", "nan"}); }, 2, "--max-step: must be a number"},
      {"t_end_inf_cli", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--t-end", "inf"}); }, 2, "--t-end: must be a number"},
      // Parameter files: a bad value is reported at its line in the parameter file.
      {"parameter_file_value_not_finite",
       [](const fs::path& d) { return run_lag_with_params(d, "<param name=\"K\" value=\"0/0\"/>"); }, 2,
       "p.xml:2: error: parameter 'K' in diagram 'lag' (set by the parameter file) is not finite: '0/0'"},
      {"parameter_file_value_malformed",
       [](const fs::path& d) { return run_lag_with_params(d, "<param name=\"tau\" value=\"0.5\"/>\n  <param name=\"K\" value=\"2 *\"/>"); },
       2, "p.xml:3: error: parameter 'K' in diagram 'lag' (set by the parameter file): "},
      {"parameter_file_unknown_name",
       [](const fs::path& d) { return run_lag_with_params(d, "<param name=\"Kp\" value=\"1\"/>"); }, 2,
       "p.xml:2: error: parameter file: Kp: diagram 'lag' has no parameter 'Kp'; did you mean 'K'?"},
      // Output files.
      {"out_dev_full", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--out", "/dev/full"}); }, 4,
       "cannot write '/dev/full': it is a character device; only a regular file is replaced",
       [](const fs::path&) { EXPECT_TRUE(fs::is_character_file("/dev/full")); }},
      {"out_dev_null", [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--out", "/dev/null"}); }, 4,
       "cannot write '/dev/null': it is a character device",
       [](const fs::path&) { EXPECT_TRUE(fs::is_character_file("/dev/null")); }},
      {"out_directory",
       [](const fs::path& d) {
         fs::create_directory(d / "folder");
         return run_lag(d, R"(t_end="1")", {"--out", (d / "folder").string()});
       },
       4, "it is a directory"},
      {"out_read_only",
       [](const fs::path& d) {
         write_file(d / "kept.csv", "keep me\n");
         fs::permissions(d / "kept.csv", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
         return run_lag(d, R"(t_end="1")", {"--out", (d / "kept.csv").string()});
       },
       4, "the file is read-only",
       [](const fs::path& d) { EXPECT_EQ(cli_testing::slurp(d / "kept.csv"), "keep me\n"); }},
      {"json_fails_after_csv",
       [](const fs::path& d) {
         fs::create_directory(d / "summary.json");
         return run_lag(d, R"(t_end="1")", {"--json", (d / "summary.json").string()});
       },
       4, "summary.json': it is a directory"},
      {"same_path_out_and_json",
       [](const fs::path& d) { return run_lag(d, R"(t_end="1")", {"--json", (d / "out.csv").string()}); }, 2,
       "two outputs share the path"},
      {"same_path_through_a_link",
       [](const fs::path& d) {
         fs::create_symlink(d / "out.csv", d / "alias.json");
         return run_lag(d, R"(t_end="1")", {"--json", (d / "alias.json").string()});
       },
       2, "two outputs share the path"},
  };
}

class ReliabilityCli : public cli_testing::CliTest {};

class Reliability : public cli_testing::CliTest, public ::testing::WithParamInterface<Case> {};

// CPU seconds of the finished child processes so far: the work a case did, whatever
// the load of the machine (its wall time is not a measure on a shared CI machine).
double children_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(e.path(), dir).string());
  return names;
}

TEST_P(Reliability, RefusedWithAMessageAndNothingWritten) {
  const Case& c = GetParam();
  const std::vector<std::string> args = c.setup(dir_);
  const std::set<std::string> before = listing(dir_);
  const double cpu_before = children_cpu_seconds();
  const auto r = run(args);
  const double seconds = children_cpu_seconds() - cpu_before;
  EXPECT_EQ(r.code, c.code) << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.message));
  EXPECT_EQ(listing(dir_), before) << "the run wrote or removed files";
  EXPECT_LT(seconds, 5.0) << "bounded work: each case is refused up front (CPU seconds)";
  if (c.after) c.after(dir_);
}

INSTANTIATE_TEST_SUITE_P(Issue17, Reliability, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

// Symbolic links are followed (framework/io/output_files.h): the file they name is
// replaced and the link stays a link.
TEST_F(ReliabilityCli, OutputThroughASymlinkReplacesItsTarget) {
  write_file(path("lag.xml"), lag_diagram());
  write_file(path("real.csv"), "old\n");
  fs::create_symlink(path("real.csv"), path("link.csv"));
  const auto r = run({"run", path("lag.xml").string(), "--out", path("link.csv").string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(path("link.csv")));
  EXPECT_EQ(cli_testing::slurp(path("real.csv")).rfind("time,y\n", 0), 0u);
}

// CPU bounds hold for the release build; AddressSanitizer and UBSan at -O1 (the
// sanitizer stage) run this case about 18 times slower.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSanitizerSlowdown = 20.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double kSanitizerSlowdown = 20.0;
#else
constexpr double kSanitizerSlowdown = 1.0;
#endif
#else
constexpr double kSanitizerSlowdown = 1.0;
#endif

// A valid name of 300,000 letters is only long: the diagram loads and runs.
TEST_F(ReliabilityCli, AVeryLongBlockNameIsAcceptedWithoutRecursion) {
  const std::string name(300000, 'g');
  write_file(path("long.xml"), lag_diagram(R"(t_end="1")", "<block type=\"Gain\" name=\"" + name + "\" K=\"3\"/>\n"
                                           "<connect from=\"lag\" to=\"" + name + "\"/>\n"));
  const auto r = run({"check", path("long.xml").string()});
  EXPECT_EQ(r.code, 0) << r.err.substr(0, 400);
}

// The 4,000-loop algebraic system: `check` compiles and reports it without solving it.
TEST_F(ReliabilityCli, CheckOfFourThousandCoupledLoopsIsQuick) {
  write_file(path("loops.xml"), coupled_loops(4000));
  const double cpu_before = children_cpu_seconds();
  const auto r = run({"check", path("loops.xml").string()});
  const double seconds = children_cpu_seconds() - cpu_before;
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("algebraic loops: 1"));
  EXPECT_THAT(r.out, HasSubstr("(4000 unknowns)"));
  EXPECT_LT(seconds, 3.0 * kSanitizerSlowdown) << "CPU seconds; settling the loops took 9.5 s";
}

}  // namespace
}  // namespace blocksim
