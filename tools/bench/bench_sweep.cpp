// bench_sweep: throughput of `blocksim sweep` (framework/studies/sweep.h) on the cascade E2
// diagram, --runs runs (default 16, ML from 2.5 to 8 kg) with one thread and with two,
// best of --reps sweeps each, and the ratio (target: >= 1.6 on two cores). Checks
// that both give identical rows. Then the cost per run of what a run needs before it
// can be solved: reading, flattening and compiling the file (run_diagram's way,
// "reload") against re-creating the blocks of a DiagramTemplate and compiling them
// ("reuse"), mean of --reps-setup repetitions, beside the mean solve time.
//
//   bench_sweep [--runs N] [--reps N] [--reps-setup N] [--diagram FILE]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/studies/diagram_template.h"
#include "framework/io/parameter_file.h"
#include "framework/studies/sweep.h"
#include "framework/loader/xml_loader.h"
#include "tools/bench/bench_options.h"

namespace {

using namespace blocksim;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool same_rows(const std::vector<SweepRow>& a, const std::vector<SweepRow>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const SweepRow &x = a[i], &y = b[i];
    if (x.status != y.status || x.message != y.message || x.metrics != y.metrics || x.run.values != y.run.values ||
        x.stats.steps != y.stats.steps || x.stats.rhs_evals != y.stats.rhs_evals)
      return false;
  }
  return true;
}

struct Options {
  int runs = 16, reps = 3, reps_setup = 50;
  std::string diagram = BLOCKSIM_DIAGRAM_DIR "/closed_loop_cascade.xml";
};

// Best-of-reps sweeps with one thread and with two; whether both gave the same rows.
// rows[1] keeps the one-thread rows.
bool throughput(const DiagramTemplate& t, const Options& o, std::vector<SweepRow>& rows) {
  SweepSpec spec;
  GridAxis ml{"ML", {}};
  for (int i = 0; i < o.runs; ++i)
    ml.values.push_back(format_number(o.runs == 1 ? 2.5 : 2.5 + 5.5 * i / (o.runs - 1)));
  spec.grid.push_back(ml);
  spec.metrics = "step";

  std::printf("bench_sweep: %s, %d runs (ML = 2.5 .. 8 kg), best of %d sweeps\n", t.name().c_str(), o.runs, o.reps);
  double wall[3] = {0, 0, 0};
  std::vector<SweepRow> by_jobs[3];
  for (int jobs : {1, 2}) {
    spec.jobs = jobs;
    double best = 1e300;
    for (int r = 0; r < o.reps; ++r) {
      auto start = Clock::now();
      by_jobs[jobs] = run_sweep(t, spec);
      best = std::min(best, seconds_since(start));
    }
    wall[jobs] = best;
    std::printf("  --jobs %d: %7.3f s, %6.1f runs/s\n", jobs, best, o.runs / best);
  }
  const bool same = same_rows(by_jobs[1], by_jobs[2]);
  std::printf("  throughput ratio --jobs 2 / --jobs 1: %.2fx (target >= 1.6 on 2 cores); rows identical: %s\n",
              wall[1] / wall[2], same ? "yes" : "NO");
  rows = std::move(by_jobs[1]);
  return same;
}

// Setup per run: reload (run_diagram's path) against reuse (the template's).
void setup_costs(const DiagramTemplate& t, const Options& o, const std::vector<SweepRow>& rows) {
  auto start = Clock::now();
  for (int r = 0; r < o.reps_setup; ++r) {
    LoadOptions load;
    load.overrides = {{"ML", "5"}};
    LoadedDiagram loaded = load_diagram(o.diagram, load);
    if (compile(std::move(loaded.diagram))->num_states() <= 0) throw std::runtime_error("no states after reload");
  }
  const double reload = seconds_since(start) / o.reps_setup;
  start = Clock::now();
  for (int r = 0; r < o.reps_setup; ++r) {
    DiagramInstance inst = t.instantiate({{"ML", "5"}});
    if (inst.model->num_states() <= 0 || !inst.reused) throw std::runtime_error("the template was not reused");
  }
  const double reuse = seconds_since(start) / o.reps_setup;
  double solve = 0;
  for (const auto& row : rows) solve += row.solve_seconds / static_cast<double>(rows.size());
  std::printf("  setup per run: reload (read, flatten, compile) %.3f ms, reuse (re-create blocks, compile) %.3f ms: "
              "%.1fx less; mean solve %.1f ms, so reuse saves %.1f %% of a run\n",
              1e3 * reload, 1e3 * reuse, reload / reuse, 1e3 * solve, 100 * (reload - reuse) / (reload + solve));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sweep throughput with one and two threads, and the cost of a run's setup", "bench_sweep"};
  Options o;
  app.add_option("--runs", o.runs, "runs per sweep")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--reps", o.reps, "sweeps per thread count, the best kept")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--reps-setup", o.reps_setup, "repetitions of the setup timing")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--diagram", o.diagram, "diagram to sweep over ML")->capture_default_str();
  return bench::run_bench(app, argc, argv, [&] {
    auto t = DiagramTemplate::load(o.diagram);
    std::vector<SweepRow> rows;
    const bool same = throughput(*t, o, rows);
    setup_costs(*t, o, rows);
    return same ? 0 : 1;
  });
}
