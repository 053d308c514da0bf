// bench_scaling: how load, compile and solve times grow with the size of a diagram.
//
// For each N of --n (default 1,10,100,1000) it builds N copies of the cascade
// closed loop (tools/bench/scaling_diagram.h), loads, compiles and simulates it for
// --t-end seconds (default 1) with CVODE BDF and --linear-solver (default auto:
// dense below 60 states, KLU above), logging two signals on a 1 ms grid. Every copy
// follows the same trajectory, so the solver takes the same steps at every N and
// solve time per actuator measures the cost of one right-hand side, one Jacobian
// and one factorisation per actuator as N grows. Then it loads and compiles, without
// solving, a diagram of about --compile-blocks blocks (default 100000).
//
// --jacobian (default both) runs each N with the finite-difference Jacobian (fd:
// CVODE's own difference quotients for dense, the coloured ones for KLU), the
// analytic one (framework/jacobian/analytic_jacobian.h), or both, one after the other, so
// that one run compares them: right-hand sides, Jacobians, and the time spent
// computing Jacobians ("jac s"; not measured for CVODE's internal dense quotients).
//
// Memory is the process's peak resident set (getrusage) after each run; the runs
// go in increasing size, so each figure is that run's peak. Times are wall and
// process CPU seconds; runs with N <= 10 are repeated 5 times, N <= 100 twice, and
// the fastest is kept.
//
//   bench_scaling [--n 1,10,100,1000] [--t-end T] [--linear-solver S] [--jacobian both|fd|analytic|auto]
//                 [--compile-blocks B] [--json FILE] [--diagram-dir DIR]
#include <sys/resource.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/model/compiled_model.h"
#include "framework/jacobian/jacobian_sparsity.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"
#include "tools/bench/bench_options.h"
#include "tools/bench/scaling_diagram.h"

namespace {

using namespace blocksim;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the process: on a shared machine, wall time also counts the waits for
// a core; CPU time does not.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double max_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

struct Run {
  int n = 0, states = 0, blocks = 0;
  double load_s = 0, compile_s = 0, solve_s = 0, rss_mb = 0;
  double load_cpu_s = 0, compile_cpu_s = 0, solve_cpu_s = 0;
  std::string linear_solver, jacobian;
  long steps = 0, rhs_evals = 0, jac_evals = 0;
  double jac_s = 0;
  int colours = 0, nonzeros = 0;
  double x_end = 0, spread = 0;  // x of the first actuator at t_end; |x_first - x_last| max
  std::string failure;
  double per_actuator() const { return solve_s / n; }
  double cpu_per_actuator() const { return solve_cpu_s / n; }
};

struct Loaded {
  std::unique_ptr<CompiledModel> model;
  SimulationOptions options;
  double load_s = 0, compile_s = 0, load_cpu_s = 0, compile_cpu_s = 0;
};

Loaded load_and_compile(const std::string& dir, int n, double t_end) {
  Loaded l;
  const std::string xml = bench::actuator_array_xml(n, t_end);
  auto start = Clock::now();
  double cpu = cpu_seconds();
  LoadedDiagram d = load_diagram_text(xml, dir + "/actuator_array.xml");
  l.load_s = seconds_since(start);
  l.load_cpu_s = cpu_seconds() - cpu;
  l.options = d.simulation;
  start = Clock::now();
  cpu = cpu_seconds();
  l.model = compile(std::move(d.diagram));
  l.compile_s = seconds_since(start);
  l.compile_cpu_s = cpu_seconds() - cpu;
  return l;
}

Run run(const std::string& dir, int n, double t_end, LinearSolverKind linear_solver, JacobianKind jacobian) {
  Loaded l = load_and_compile(dir, n, t_end);
  Run r;
  r.n = n;
  r.states = l.model->num_states();
  r.blocks = l.model->num_blocks();
  r.load_s = l.load_s;
  r.compile_s = l.compile_s;
  r.load_cpu_s = l.load_cpu_s;
  r.compile_cpu_s = l.compile_cpu_s;
  l.options.solver.linear_solver = linear_solver;
  l.options.solver.jacobian = jacobian;
  // Small runs are repeated and the fastest kept: a millisecond run on a shared
  // machine is mostly noise otherwise.
  const int reps = n <= 10 ? 5 : n <= 100 ? 2 : 1;
  SimulationResult res;
  for (int rep = 0; rep < reps; ++rep) {
    const double cpu = cpu_seconds();
    res = simulate(*l.model, l.options);
    const double cpu_s = cpu_seconds() - cpu;
    r.solve_cpu_s = rep == 0 ? cpu_s : std::min(r.solve_cpu_s, cpu_s);
    r.solve_s = rep == 0 ? res.solve_seconds : std::min(r.solve_s, res.solve_seconds);
  }
  r.linear_solver = res.linear_solver;
  r.jacobian = res.jacobian;
  r.jac_s = res.stats.jac_seconds;
  r.steps = res.stats.steps;
  r.rhs_evals = res.stats.rhs_evals;
  r.jac_evals = res.stats.jac_evals;
  if (res.failure) r.failure = *res.failure;
  ColumnColouring c = colour_columns(jacobian_sparsity(*l.model));
  r.colours = c.colours;
  r.nonzeros = jacobian_sparsity(*l.model).nonzeros();
  std::vector<double> first = res.column("x_first"), last = res.column("x_last");
  if (!first.empty()) r.x_end = first.back();
  for (size_t i = 0; i < first.size(); ++i) r.spread = std::max(r.spread, std::abs(first[i] - last[i]));
  r.rss_mb = max_rss_mb();
  return r;
}

struct Options {
  std::vector<int> sizes{1, 10, 100, 1000};
  double t_end = 1.0;
  std::string linear_solver = "auto", jacobian = "both", json_path, dir = BLOCKSIM_DIAGRAM_DIR;
  int compile_blocks = 100000;
};

nlohmann::json run_json(const Run& r) {
  return {{"n", r.n},
          {"states", r.states},
          {"blocks", r.blocks},
          {"linear_solver", r.linear_solver},
          {"jacobian", r.jacobian},
          {"jac_s", r.jac_s},
          {"load_s", r.load_s},
          {"compile_s", r.compile_s},
          {"solve_s", r.solve_s},
          {"seconds_per_actuator", r.per_actuator()},
          {"load_cpu_s", r.load_cpu_s},
          {"compile_cpu_s", r.compile_cpu_s},
          {"solve_cpu_s", r.solve_cpu_s},
          {"cpu_seconds_per_actuator", r.cpu_per_actuator()},
          {"steps", r.steps},
          {"rhs_evals", r.rhs_evals},
          {"jac_evals", r.jac_evals},
          {"jacobian_nonzeros", r.nonzeros},
          {"jacobian_colours", r.colours},
          {"x_end", r.x_end},
          {"max_rss_mb", r.rss_mb}};
}

// Every size with every Jacobian asked for, one table row each; false when a run
// failed or its copies disagree.
bool run_sizes(const Options& o, nlohmann::json& runs) {
  const LinearSolverKind linear_solver = parse_choice<LinearSolverKind>(o.linear_solver);
  std::vector<JacobianKind> jacobians{JacobianKind::Fd, JacobianKind::Analytic};
  if (o.jacobian != "both") jacobians = {parse_choice<JacobianKind>(o.jacobian)};
  std::printf("bench_scaling: N cascade-controlled actuators, %g s simulated, CVODE BDF rtol 1e-6, linear solver %s, "
              "Jacobian %s\n",
              o.t_end, o.linear_solver.c_str(), o.jacobian.c_str());
  std::printf("times in seconds, wall (CPU)\n");
  std::printf("%5s %6s %6s %6s %8s %15s %15s %17s %19s %5s %6s %4s %7s %3s %6s\n", "N", "states", "blocks", "linsol",
              "jacobian", "load", "compile", "solve", "solve per actuator", "steps", "rhs", "jacs", "jac s", "col",
              "RSS MB");
  bool ok = true;
  for (int n : o.sizes)
    for (JacobianKind kind : jacobians) {
      Run r = run(o.dir, n, o.t_end, linear_solver, kind);
      char jac_s[16] = "-";  // CVODE's internal dense and band quotients are not timed
      if (r.jac_s > 0) std::snprintf(jac_s, sizeof jac_s, "%7.4f", r.jac_s);
      std::printf("%5d %6d %6d %6s %8s %6.3f (%6.3f) %6.3f (%6.3f) %7.3f (%7.3f) %8.5f (%8.5f) %5ld %6ld %4ld %7s "
                  "%3d %6.1f\n",
                  r.n, r.states, r.blocks, r.linear_solver.c_str(), r.jacobian.c_str(), r.load_s, r.load_cpu_s,
                  r.compile_s, r.compile_cpu_s, r.solve_s, r.solve_cpu_s, r.per_actuator(), r.cpu_per_actuator(),
                  r.steps, r.rhs_evals, r.jac_evals, jac_s, r.colours, r.rss_mb);
      std::fflush(stdout);
      if (!r.failure.empty() || r.spread > 1e-9) {
        std::printf("  %s\n", r.failure.empty() ? "copies disagree" : r.failure.c_str());
        ok = false;
      }
      runs.push_back(run_json(r));
    }
  return ok;
}

// Load and compile, without solving, a diagram of about o.compile_blocks blocks.
nlohmann::json compile_only(const Options& o) {
  const int per_copy = load_and_compile(o.dir, 1, o.t_end).model->num_blocks();  // from a one-copy diagram
  const int n = (o.compile_blocks + per_copy - 1) / per_copy;
  Loaded l = load_and_compile(o.dir, n, o.t_end);
  const double rss = max_rss_mb();
  std::printf("compile only: %d actuators, %d blocks, %d states: load %.3f s (CPU %.3f), compile %.3f s (CPU %.3f), "
              "RSS %.1f MB\n",
              n, l.model->num_blocks(), l.model->num_states(), l.load_s, l.load_cpu_s, l.compile_s, l.compile_cpu_s,
              rss);
  return {{"n", n},
          {"blocks", l.model->num_blocks()},
          {"states", l.model->num_states()},
          {"load_s", l.load_s},
          {"compile_s", l.compile_s},
          {"load_cpu_s", l.load_cpu_s},
          {"compile_cpu_s", l.compile_cpu_s},
          {"max_rss_mb", rss}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"how load, compile and solve times grow with the size of a diagram", "bench_scaling"};
  Options o;
  app.add_option("--n", o.sizes, "numbers of actuator copies")->delimiter(',')->capture_default_str();
  app.add_option("--t-end", o.t_end, "simulated time [s]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--linear-solver", o.linear_solver, choice_help<LinearSolverKind>())
      ->check(CLI::IsMember(choice_names<LinearSolverKind>()))
      ->capture_default_str();
  std::vector<std::string> jacobians = choice_names<JacobianKind>();
  jacobians.push_back("both");
  app.add_option("--jacobian", o.jacobian, "both (fd, then analytic) | " + choice_help<JacobianKind>())
      ->check(CLI::IsMember(jacobians))
      ->capture_default_str();
  app.add_option("--compile-blocks", o.compile_blocks, "blocks of the compile-only diagram (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--json", o.json_path, "write the figures as JSON");
  app.add_option("--diagram-dir", o.dir, "folder of the shipped diagrams")->capture_default_str();
  return bench::run_bench(app, argc, argv, [&] {
    nlohmann::json runs = nlohmann::json::array();
    const bool ok = run_sizes(o, runs);
    const nlohmann::json compiled = o.compile_blocks > 0 ? compile_only(o) : nlohmann::json(nullptr);
    if (!o.json_path.empty())
      bench::write_json(o.json_path, {{"t_end", o.t_end},
                                      {"linear_solver", o.linear_solver},
                                      {"jacobian", o.jacobian},
                                      {"runs", runs},
                                      {"compile_only", compiled}});
    return ok ? 0 : 1;
  });
}
