// blocksim sweep DIAGRAM.xml [--grid NAME=V1,V2,...]... [--monte-carlo N
//   --dist NAME=normal(MU,SIGMA)|uniform(LO,HI)... --seed S] [--metrics step|tracking]
//   --jobs J --out RESULTS.csv
// One row per run, in a fixed order whatever J is; a failed run is a row saying why.
// The diagram is read and compiled once; each run re-creates only its blocks.
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <set>

#include "framework/studies/batch.h"
#include "framework/error.h"
#include "framework/studies/objective.h"
#include "framework/studies/sweep.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_support.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {

struct SweepArgs {
  std::string diagram;
  std::vector<std::string> grid, dists, params, sets;
  int monte_carlo = 0;
  std::uint64_t seed = 1;
  std::string metrics, signal = "x", ref = "x_ref";
  int jobs = 0;
  SimulationOverrides sim;
  std::string output_times, out;
  bool quiet = false;
};

int sweep(const SweepArgs& a, bool seed_given) {
  using Clock = std::chrono::steady_clock;
  SweepSpec spec;
  std::set<std::string> names;
  for (const auto& g : a.grid) {
    spec.grid.push_back(parse_grid(g));
    if (!names.insert(spec.grid.back().name).second)
      throw InputError("--grid '" + g + "': " + spec.grid.back().name + " is swept twice");
  }
  for (const auto& d : a.dists) {
    spec.distributions.push_back(parse_distribution(d));
    if (!names.insert(spec.distributions.back().name).second)
      throw InputError("--dist '" + d + "': " + spec.distributions.back().name + " is swept twice");
  }
  if (a.monte_carlo > 0 && spec.distributions.empty())
    throw InputError("--monte-carlo " + std::to_string(a.monte_carlo) + ": give the distributions to sample with --dist");
  if (a.monte_carlo == 0 && !spec.distributions.empty())
    throw InputError("--dist '" + a.dists.front() + "': give the number of samples with --monte-carlo N");
  if (seed_given && a.monte_carlo == 0) throw InputError("--seed: only Monte Carlo sampling (--monte-carlo N) uses a seed");
  spec.monte_carlo = a.monte_carlo;
  spec.seed = a.seed;
  if (!a.metrics.empty()) metric_names(a.metrics);  // checks the kind
  spec.metrics = a.metrics;
  spec.signal = a.signal;
  spec.reference = a.ref;
  spec.jobs = a.jobs;
  spec.simulation = a.sim;
  if (!a.output_times.empty()) spec.simulation.output_times = parse_number_list(a.output_times, "--output-times");
  spec.simulation.progress = false;

  auto load_start = Clock::now();
  LoadOptions base;
  base.overrides = collect_overrides(a.params, a.sets);
  auto diagram = DiagramTemplate::load(a.diagram, base);
  double load_seconds = std::chrono::duration<double>(Clock::now() - load_start).count();
  for (size_t i = 0; i < spec.grid.size(); ++i) require_parameter(*diagram, spec.grid[i].name, "--grid", a.grid[i]);
  for (size_t i = 0; i < spec.distributions.size(); ++i)
    require_parameter(*diagram, spec.distributions[i].name, "--dist", a.dists[i]);
  if (!spec.metrics.empty())
    for (const auto& column : {spec.signal, spec.reference}) {
      const auto& logged = diagram->log_columns();
      if (std::find(logged.begin(), logged.end(), column) == logged.end()) {
        std::string list;
        for (const auto& c : logged) list += (list.empty() ? "" : ", ") + c;
        throw InputError("--metrics " + spec.metrics + " needs a logged column '" + column + "' (columns: " + list +
                         "; choose with --signal and --ref)");
      }
    }

  std::string out = a.out.empty() ? default_output_path(a.diagram, "_sweep.csv") : a.out;
  size_t total = plan_sweep(spec).size();
  int threads = std::min<int>(resolve_jobs(spec.jobs), static_cast<int>(std::max<size_t>(1, total)));
  bool terminal = stderr_is_terminal() && !a.quiet;
  std::mutex m;
  auto started = Clock::now();
  std::vector<SweepRow> rows = run_sweep(*diagram, spec, [&](size_t done, size_t n) {
    if (!terminal) return;
    std::lock_guard<std::mutex> lock(m);
    std::fprintf(stderr, "\rsweep: %zu/%zu runs", done, n);
    std::fflush(stderr);
  });
  double wall = std::chrono::duration<double>(Clock::now() - started).count();
  if (terminal) std::fprintf(stderr, "\r%40s\r", "");
  write_sweep_csv(out, spec, rows);

  size_t ok = 0, failed = 0, errors = 0;
  for (const auto& r : rows) (r.status == "ok" ? ok : r.status == "failed" ? failed : errors)++;
  if (!a.quiet) {
    std::cout << "sweep: " << diagram->name() << ", " << rows.size() << " runs (" << ok << " ok, " << failed
              << " solver failures, " << errors << " bad input) on " << threads << " thread" << (threads == 1 ? "" : "s")
              << " in " << std::fixed << std::setprecision(2) << wall << " s, " << std::setprecision(1)
              << (wall > 0 ? static_cast<double>(rows.size()) / wall : 0.0) << " runs/s (load and compile once: "
              << std::setprecision(4) << load_seconds << " s) -> " << out << "\n"
              << std::defaultfloat;
    for (const auto& r : rows)
      if (r.status != "ok") std::cout << "  run " << r.run.index << ": " << r.status << ": " << r.message << "\n";
  }
  return 0;
}

}  // namespace

Action add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand("sweep", "run a diagram over a parameter grid or Monte Carlo samples, in parallel");
  sub->add_option("diagram", a->diagram, "diagram XML file")->required()->check(CLI::ExistingFile);
  sub->add_option("--grid", a->grid, "sweep a parameter over values: NAME=V1,V2,... (repeatable: every combination)");
  sub->add_option("--monte-carlo", a->monte_carlo, "number of random samples (per grid point)")
      ->check(CLI::Range(0, static_cast<int>(kMaxSweepRuns)));
  sub->add_option("--dist", a->dists, "sampled parameter: NAME=normal(MU,SIGMA) or NAME=uniform(LO,HI) (repeatable)");
  CLI::Option* seed = sub->add_option("--seed", a->seed, "seed of the Monte Carlo samples (default 1)");
  sub->add_option("--metrics", a->metrics, "step | tracking: metrics of --signal against --ref, per run");
  sub->add_option("--signal", a->signal, "logged column the metrics judge (default x)");
  sub->add_option("--ref", a->ref, "logged reference column (default x_ref)");
  sub->add_option("--jobs,-j", a->jobs, "parallel runs (default: one per core)")->check(CLI::Range(0, 1024));
  sub->add_option("--params", a->params, "parameter file applied to every run before --set (repeatable)")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", a->sets, "override a parameter in every run: NAME=VALUE (repeatable)");
  add_simulation_options(*sub, a->sim, a->output_times);
  sub->add_option("--out", a->out, "results CSV (default out/<diagram>_sweep.csv)");
  sub->add_flag("--quiet,-q", a->quiet, "print nothing on success");
  return [a, seed]() { return sweep(*a, seed->count() > 0); };
}

}  // namespace blocksim::cli
