// bench_sweep: throughput of `blocksim sweep` (framework/studies/sweep.h) on the cascade E2
// diagram, --runs runs (default 16, ML from 2.5 to 8 kg) with one thread and with two,
// best of --reps sweeps each, and the ratio (target: >= 1.6 on two cores). Checks
// that both give identical rows. Then the cost per run of what a run needs before it
// can be solved: reading, flattening and compiling the file (run_diagram's way,
// "reload") against re-creating the blocks of a DiagramTemplate and a workspace on
// its shared layout ("reuse"), mean of --reps-setup repetitions, beside the mean solve time.
//
//   bench_sweep [--runs N] [--reps N] [--reps-setup N] [--diagram FILE]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/studies/diagram_template.h"
#include "framework/io/parameter_file.h"
#include "framework/studies/sweep.h"
#include "framework/loader/xml_loader.h"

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

}  // namespace

int main(int argc, char** argv) {
  int runs = 16, reps = 3, reps_setup = 50;
  std::string diagram = BLOCKSIM_DIAGRAM_DIR "/closed_loop_cascade.xml";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (i + 1 < argc && a == "--runs") runs = std::atoi(argv[++i]);
    else if (i + 1 < argc && a == "--reps") reps = std::atoi(argv[++i]);
    else if (i + 1 < argc && a == "--reps-setup") reps_setup = std::atoi(argv[++i]);
    else if (i + 1 < argc && a == "--diagram") diagram = argv[++i];
    else {
      std::cerr << "usage: " << argv[0] << " [--runs N] [--reps N] [--reps-setup N] [--diagram FILE]\n";
      return 2;
    }
  }
  if (runs < 1 || reps < 1 || reps_setup < 1) {
    std::cerr << "bench_sweep: --runs, --reps and --reps-setup must be >= 1\n";
    return 2;
  }
  try {
    auto t = DiagramTemplate::load(diagram);
    SweepSpec spec;
    GridAxis ml{"ML", {}};
    for (int i = 0; i < runs; ++i)
      ml.values.push_back(format_number(runs == 1 ? 2.5 : 2.5 + 5.5 * i / (runs - 1)));
    spec.grid.push_back(ml);
    spec.metrics = "step";

    std::printf("bench_sweep: %s, %d runs (ML = 2.5 .. 8 kg), best of %d sweeps\n", t->name().c_str(), runs, reps);
    double wall[3] = {0, 0, 0};
    std::vector<SweepRow> rows[3];
    for (int jobs : {1, 2}) {
      spec.jobs = jobs;
      double best = 1e300;
      for (int r = 0; r < reps; ++r) {
        auto start = Clock::now();
        rows[jobs] = run_sweep(*t, spec);
        best = std::min(best, seconds_since(start));
      }
      wall[jobs] = best;
      std::printf("  --jobs %d: %7.3f s, %6.1f runs/s\n", jobs, best, runs / best);
    }
    double ratio = wall[1] / wall[2];
    bool same = same_rows(rows[1], rows[2]);
    std::printf("  throughput ratio --jobs 2 / --jobs 1: %.2fx (target >= 1.6 on 2 cores); rows identical: %s\n",
                ratio, same ? "yes" : "NO");

    // Setup per run: reload (run_diagram's path) against reuse (the template's).
    double reload = 0, reuse = 0, solve = 0;
    {
      auto start = Clock::now();
      for (int r = 0; r < reps_setup; ++r) {
        LoadOptions o;
        o.overrides = {{"ML", "5"}};
        LoadedDiagram loaded = load_diagram(diagram, o);
        auto model = compile(std::move(loaded.diagram));
        if (model->num_states() <= 0) return 1;
      }
      reload = seconds_since(start) / reps_setup;
    }
    {
      auto start = Clock::now();
      for (int r = 0; r < reps_setup; ++r) {
        DiagramInstance inst = t->instantiate({{"ML", "5"}});
        if (inst.model->num_states() <= 0 || !inst.reused) return 1;
      }
      reuse = seconds_since(start) / reps_setup;
    }
    for (const auto& row : rows[1]) solve += row.solve_seconds / static_cast<double>(rows[1].size());
    std::printf("  setup per run: reload (read, flatten, compile) %.3f ms, reuse (re-create blocks and a workspace on the shared layout) %.3f ms: "
                "%.1fx less; mean solve %.1f ms, so reuse saves %.1f %% of a run\n",
                1e3 * reload, 1e3 * reuse, reload / reuse, 1e3 * solve, 100 * (reload - reuse) / (reload + solve));
    return same ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "bench_sweep: " << e.what() << "\n";
    return 1;
  }
}
