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
//   bench_actuator [--reps N] [--case NAME] [--json FILE] [--diagram-dir DIR]
// --case runs one case only ("E1a", "E2 cascade", "E2 PID"), e.g. for a profiler.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/model/compiled_model.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"
#include "tools/bench/baseline_actuator.h"
#include "tools/bench/bench_options.h"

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

Row run_case(const Case& c, const std::string& dir, int reps) {
  Row row;
  row.name = c.name;
  LoadedDiagram loaded = load_diagram(dir + "/" + c.diagram);
  SimulationOptions options = loaded.simulation;
  std::unique_ptr<CompiledModel> model = compile(std::move(loaded.diagram));

  bench::BaselineConfig config = c.baseline;
  config.t_end = options.t_end;
  config.rtol = options.solver.rtol;
  config.output_interval = options.output_interval;
  if (options.solver.method != SolverMethod::CvodeBdf || options.solver.atol != 0 || options.solver.max_step != 0)
    throw std::runtime_error(c.diagram + ": the baseline can only match cvode-bdf, atol = rtol, no max_step");
  row.t_end = options.t_end;

  SimulationResult last;
  const auto diagram = [&] {
    last = simulate(*model, options);
    if (last.failure) throw std::runtime_error(c.diagram + ": " + *last.failure);
  };
  bench::BaselineResult base;
  const auto baseline = [&] { base = bench::run_baseline(config); };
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
  std::printf("%-12s %6s | %10s %8s %8s | %10s %8s %8s | %6s %10s\n", "case", "t_end", "diagram", "steps",
              "rhs", "baseline", "steps", "rhs", "ratio", "cpu ratio");
  std::printf("%-12s %6s | %10s %8s %8s | %10s %8s %8s | %6s %10s\n", "", "[s]", "[ms]", "", "", "[ms]", "",
              "", "", "");
  for (const Row& r : rows)
    std::printf("%-12s %6.1f | %10.2f %8ld %8ld | %10.2f %8ld %8ld | %5.2fx %9.2fx\n", r.name.c_str(),
                r.t_end, r.diagram.median_ms, r.diagram.steps, r.diagram.rhs_evals, r.baseline.median_ms,
                r.baseline.steps, r.baseline.rhs_evals, r.ratio(), r.cpu_ratio());
  std::printf("\nratio = diagram / baseline median wall solve time (cpu ratio: of their CPU times);\n"
              "target <= 1.25x, E2 cascade well under 50 ms.\n");
  std::printf("per rhs evaluation [us]:");
  for (const Row& r : rows)
    std::printf("  %s %.2f / %.2f", r.name.c_str(), 1e3 * r.diagram.median_ms / double(r.diagram.rhs_evals),
                1e3 * r.baseline.median_ms / double(r.baseline.rhs_evals));
  std::printf("  (diagram / baseline, whole solve over rhs count)\n");
}

nlohmann::json to_json(const std::vector<Row>& rows, int reps) {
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
  return {{"repetitions", reps}, {"cases", cases}};
}

int run_cases(const bench::CommonOptions& o, const std::string& only) {
  const std::vector<Case> cases{
      {"E1a", "open_loop_step.xml", bench::e1a_config()},
      {"E2 cascade", "closed_loop_cascade.xml", bench::step_config(bench::BaselineMode::kClosedLoopCascade)},
      {"E2 PID", "closed_loop_pid.xml", bench::step_config(bench::BaselineMode::kClosedLoopPid)},
  };
  std::vector<Row> rows;
  for (const Case& c : cases)
    if (only.empty() || c.name == only) rows.push_back(run_case(c, o.diagram_dir, o.reps));
  if (rows.empty()) {
    std::cerr << "bench_actuator: no case '" << only << "' (E1a, E2 cascade, E2 PID)\n";
    return 2;
  }
  print(rows, o.reps);
  if (!o.json.empty()) bench::write_json(o.json, to_json(rows, o.reps));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"diagram solve times against the hand-coded baseline", "bench_actuator"};
  bench::CommonOptions o{7, "", BLOCKSIM_DIAGRAM_DIR};
  std::string only;
  bench::add_common_options(app, o);
  app.add_option("--case", only, "only this case (E1a, E2 cascade, E2 PID)");
  return bench::run_bench(app, argc, argv, [&] { return run_cases(o, only); });
}
