// bench_actuator: solve time of the shipped actuator diagrams against the hand-coded
// baseline (tools/bench/baseline_actuator), for E1a and E2 (cascade and PID).
//
// Each case is loaded and compiled once; only simulate() is timed, as is the whole of
// run_baseline() (which sets up CVODE and records its samples, as simulate() does).
// Both use CVODE BDF with the diagram's rtol, atol = rtol * nominal per state, and
// the same 1 ms output grid. Reported: the median over --reps repetitions in this
// process (after one untimed warm-up run of each; diagram and baseline runs
// alternate) of the wall time, their ratio, the same ratio of the thread's CPU time
// (which a busy machine disturbs less: waiting for a core does not count), and the
// solver work
// (steps and right-hand-side evaluations, Jacobian difference quotients included),
// so a ratio can be told apart into "more work" and "slower work".
//
//   bench_actuator [--reps N] [--case NAME] [--json FILE] [--diagram-dir DIR] [--callgrind]
// --case runs one case only ("E1a", "E2 cascade", "E2 PID"), e.g. for a profiler.
// --no-zero-crossing solves the diagrams without event detection.
// --callgrind then runs each case's diagram solve and its baseline solve once more,
// each in a process of its own under callgrind, and prints their instruction counts
// side by side and where the diagram's instructions go (tools/bench/callgrind_profile.h).
// (--only diagram|baseline is that process: one solve of the one side, untimed.)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/model/compiled_model.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"
#include "tools/bench/baseline_actuator.h"
#include "tools/bench/bench_options.h"
#include "tools/bench/callgrind_profile.h"

namespace {

using namespace blocksim;
using Clock = std::chrono::steady_clock;

struct Case {
  std::string name;
  std::string diagram;  // file name in the diagram directory
  bench::BaselineConfig baseline;
};

struct Timing {
  double median_ms = 0, min_ms = 0;  // wall
  double cpu_median_ms = 0;          // this thread's CPU time
  long steps = 0, rhs_evals = 0;
};

struct Row {
  std::string name;
  double t_end = 0;
  Timing diagram, baseline;
  double ratio() const { return diagram.median_ms / baseline.median_ms; }
  double cpu_ratio() const { return diagram.cpu_median_ms / baseline.cpu_median_ms; }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Sample {
  double wall_ms, cpu_ms;
};

template <typename F>
Sample time_ms(F&& run) {
  const double cpu0 = thread_cpu_ms();
  const auto start = Clock::now();
  run();
  const double wall = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return {wall, thread_cpu_ms() - cpu0};
}

Timing summarise(const std::vector<Sample>& samples, const SolverStats& work) {
  std::vector<double> wall, cpu;
  for (const Sample& s : samples) wall.push_back(s.wall_ms), cpu.push_back(s.cpu_ms);
  return {median(wall), *std::min_element(wall.begin(), wall.end()), median(cpu), work.steps,
          work.rhs_evals};
}

// A case ready to solve: its compiled diagram and the baseline's settings.
struct Prepared {
  SimulationOptions options;
  std::unique_ptr<CompiledModel> model;
  bench::BaselineConfig config;
};

// --no-zero-crossing: the diagrams solved without event detection, as the baseline is.
bool g_no_zero_crossing = false;

Prepared prepare(const Case& c, const std::string& dir) {
  LoadedDiagram loaded = load_diagram(dir + "/" + c.diagram);
  Prepared p{loaded.simulation, compile(std::move(loaded.diagram)), c.baseline};
  if (g_no_zero_crossing) p.options.zero_crossing = false;
  const SimulationOptions& options = p.options;
  p.config.t_end = options.t_end;
  p.config.rtol = options.solver.rtol;
  p.config.output_interval = options.output_interval;
  if (options.solver.method != SolverMethod::CvodeBdf || options.solver.atol != 0 || options.solver.max_step != 0)
    throw std::runtime_error(c.diagram + ": the baseline can only match cvode-bdf, atol = rtol, no max_step");
  return p;
}

SimulationResult solve_diagram(const Case& c, Prepared& p) {
  SimulationResult r = simulate(*p.model, p.options);
  if (r.failure) throw std::runtime_error(c.diagram + ": " + *r.failure);
  return r;
}

Row run_case(const Case& c, const std::string& dir, int reps) {
  Prepared p = prepare(c, dir);
  Row row;
  row.name = c.name;
  row.t_end = p.options.t_end;
  SimulationResult last;
  const auto diagram = [&] { last = solve_diagram(c, p); };
  bench::BaselineResult base;
  const auto baseline = [&] { base = bench::run_baseline(p.config); };
  // One untimed run of each (page in code, settle the allocator), then the two
  // alternate, so that a busy machine slows both alike.
  diagram();
  baseline();
  std::vector<Sample> d, b;
  for (int i = 0; i < reps; ++i) {
    d.push_back(time_ms(diagram));
    b.push_back(time_ms(baseline));
  }
  row.diagram = summarise(d, last.stats);
  SolverStats base_work;
  base_work.steps = base.steps;
  base_work.rhs_evals = base.rhs_evals;
  row.baseline = summarise(b, base_work);
  return row;
}

void print(const std::vector<Row>& rows, int reps) {
  std::printf("bench_actuator: median of %d solves per case (CVODE BDF, rtol as in the diagram, 1 ms output)\n\n",
              reps);
  std::printf("%-12s %6s | %8s %8s %7s %7s | %8s %8s %7s %7s | %6s %9s\n", "case", "t_end", "diagram", "cpu",
              "steps", "rhs", "baseline", "cpu", "steps", "rhs", "ratio", "cpu ratio");
  std::printf("%-12s %6s | %8s %8s %7s %7s | %8s %8s %7s %7s | %6s %9s\n", "", "[s]", "[ms]", "[ms]", "", "",
              "[ms]", "[ms]", "", "", "", "");
  for (const Row& r : rows)
    std::printf("%-12s %6.1f | %8.2f %8.2f %7ld %7ld | %8.2f %8.2f %7ld %7ld | %5.2fx %8.2fx\n", r.name.c_str(),
                r.t_end, r.diagram.median_ms, r.diagram.cpu_median_ms, r.diagram.steps, r.diagram.rhs_evals,
                r.baseline.median_ms, r.baseline.cpu_median_ms, r.baseline.steps, r.baseline.rhs_evals, r.ratio(),
                r.cpu_ratio());
  std::printf("\nratio = diagram / baseline median wall solve time (cpu ratio: of their CPU times).\n");
  std::printf("per rhs evaluation [us]:");
  for (const Row& r : rows)
    std::printf("  %s %.2f / %.2f", r.name.c_str(), 1e3 * r.diagram.median_ms / double(r.diagram.rhs_evals),
                1e3 * r.baseline.median_ms / double(r.baseline.rhs_evals));
  std::printf("  (diagram / baseline, whole solve over rhs count)\n");
}

// The instruction counts of one case: its diagram and its baseline, each solved once
// in a process of its own under callgrind (a profile of both would mix their CVODE calls).
struct Instructions {
  std::string name;
  bench::SolveBreakdown diagram, baseline;
  double ratio() const { return diagram.total / baseline.total; }
};

Instructions count_instructions(const Case& c, const std::string& dir) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string command = "'" + self + "' --diagram-dir '" + dir + "' --case '" + c.name + "'" +
                            (g_no_zero_crossing ? " --no-zero-crossing" : "") + " --only ";
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("bench_actuator." + std::to_string(getpid()) + ".callgrind")).string();
  const bench::SolveSymbols diagram{"blocksim::simulate(",
                                    "CvodeSolver::rhs(",
                                    "CompiledModel::compute_zero_crossings(",
                                    "CvodeSolver::root_functions(",
                                    "Simulator::record(",
                                    "blocksim::",
                                    {"cvLsDenseDQJac", "CvodeSolver::analytic_jacobian(", "CvodeSolver::sparse_jacobian("}};
  const bench::SolveSymbols baseline{"bench::run_baseline(", "bench::(anonymous namespace)::rhs(", "", "", "",
                                     "blocksim::", {"cvLsDenseDQJac"}};
  Instructions r;
  r.name = c.name;
  r.diagram = bench::breakdown(bench::CallgrindProfile::measure(command + "diagram", out), diagram, 1);
  r.baseline = bench::breakdown(bench::CallgrindProfile::measure(command + "baseline", out), baseline, 1);
  return r;
}

void print_instructions(const std::vector<Instructions>& rows) {
  std::printf("\ninstructions per solve (callgrind, one solve in a process of its own) [M]\n");
  std::printf("%-12s | %9s %9s | %6s\n", "case", "diagram", "baseline", "ratio");
  for (const Instructions& r : rows)
    std::printf("%-12s | %9.1f %9.1f | %5.3fx\n", r.name.c_str(), 1e-6 * r.diagram.total, 1e-6 * r.baseline.total,
                r.ratio());
  std::printf("\nwhere the instructions go [M], diagram / baseline\n");
  std::printf("%-12s | %13s %13s %13s %13s %13s %13s %13s\n", "case", "rhs", "surfaces", "interpolation", "rows",
              "Jacobian", "CVODE", "rest");
  const auto pair = [](double d, double b) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f / %.1f", 1e-6 * d, 1e-6 * b);
    return std::string(text);
  };
  for (const Instructions& r : rows) {
    const bench::SolveBreakdown &d = r.diagram, &b = r.baseline;
    std::printf("%-12s | %13s %13s %13s %13s %13s %13s %13s\n", r.name.c_str(), pair(d.rhs, b.rhs).c_str(),
                pair(d.surfaces, b.surfaces).c_str(), pair(d.interpolation, b.interpolation).c_str(),
                pair(d.rows, b.rows).c_str(), pair(d.jacobian, b.jacobian).c_str(), pair(d.cvode, b.cvode).c_str(),
                pair(d.rest, b.rest).c_str());
  }
  std::printf("(rhs without the Jacobian's difference quotients, which count under Jacobian; CVODE: its own\n"
              " work besides the callbacks and CVodeGetDky; rest: events, restarts, setup; the baseline\n"
              " records its rows inline, so they count under rest)\n");
}

nlohmann::json to_json(const std::vector<Row>& rows, const std::vector<Instructions>& counts, int reps) {
  nlohmann::json cases = nlohmann::json::array();
  const auto timing = [](const Timing& t) {
    return nlohmann::json{{"median_ms", t.median_ms}, {"min_ms", t.min_ms},
                          {"cpu_median_ms", t.cpu_median_ms}, {"steps", t.steps},
                          {"rhs_evals", t.rhs_evals}};
  };
  for (const Row& r : rows)
    cases.push_back({{"case", r.name}, {"t_end", r.t_end}, {"diagram", timing(r.diagram)},
                     {"baseline", timing(r.baseline)}, {"ratio", r.ratio()},
                     {"cpu_ratio", r.cpu_ratio()}});
  nlohmann::json instructions = nlohmann::json::array();
  const auto parts = [](const bench::SolveBreakdown& b) {
    return nlohmann::json{{"total", b.total},       {"rhs", b.rhs},   {"surfaces", b.surfaces},
                          {"interpolation", b.interpolation}, {"rows", b.rows}, {"jacobian", b.jacobian},
                          {"cvode", b.cvode},       {"rest", b.rest}};
  };
  for (const Instructions& r : counts)
    instructions.push_back({{"case", r.name}, {"diagram", parts(r.diagram)}, {"baseline", parts(r.baseline)},
                            {"ratio", r.ratio()}});
  return {{"repetitions", reps}, {"cases", cases}, {"instructions", instructions}};
}

const std::vector<Case>& all_cases() {
  static const std::vector<Case> cases{
      {"E1a", "open_loop_step.xml", bench::e1a_config()},
      {"E2 cascade", "closed_loop_cascade.xml", bench::step_config(bench::BaselineMode::kClosedLoopCascade)},
      {"E2 PID", "closed_loop_pid.xml", bench::step_config(bench::BaselineMode::kClosedLoopPid)},
  };
  return cases;
}

// The process --callgrind profiles: one solve of one side of one case.
int solve_once(const Case& c, const std::string& dir, const std::string& side) {
  Prepared p = prepare(c, dir);
  if (side == "diagram") solve_diagram(c, p);
  else bench::run_baseline(p.config);
  return 0;
}

int run_cases(const bench::CommonOptions& o, const std::string& only, bool callgrind, const std::string& side) {
  std::vector<const Case*> chosen;
  for (const Case& c : all_cases())
    if (only.empty() || c.name == only) chosen.push_back(&c);
  if (chosen.empty()) {
    std::cerr << "bench_actuator: no case '" << only << "' (E1a, E2 cascade, E2 PID)\n";
    return 2;
  }
  if (!side.empty()) return solve_once(*chosen.front(), o.diagram_dir, side);
  std::vector<Row> rows;
  for (const Case* c : chosen) rows.push_back(run_case(*c, o.diagram_dir, o.reps));
  print(rows, o.reps);
  std::vector<Instructions> counts;
  if (callgrind) {
    for (const Case* c : chosen) counts.push_back(count_instructions(*c, o.diagram_dir));
    print_instructions(counts);
  }
  if (!o.json.empty()) bench::write_json(o.json, to_json(rows, counts, o.reps));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"diagram solve times against the hand-coded baseline", "bench_actuator"};
  bench::CommonOptions o{7, "", BLOCKSIM_DIAGRAM_DIR};
  std::string only, side;
  bool callgrind = false;
  bench::add_common_options(app, o);
  app.add_option("--case", only, "only this case (E1a, E2 cascade, E2 PID)");
  app.add_flag("--callgrind", callgrind,
               "also count each solve's instructions under valgrind's callgrind, with where they go");
  app.add_flag("--no-zero-crossing", g_no_zero_crossing, "solve the diagrams without zero-crossing detection");
  app.add_option("--only", side, "one untimed solve of one side (what --callgrind profiles)")
      ->check(CLI::IsMember({"diagram", "baseline"}))
      ->group("");
  return bench::run_bench(app, argc, argv, [&] { return run_cases(o, only, callgrind, side); });
}
