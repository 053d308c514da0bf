// blocksim sweep DIAGRAM.xml [--grid NAME=V1,V2,...]... [--monte-carlo N
//   --dist NAME=normal(MU,SIGMA)|uniform(LO,HI)... --seed S] [--metrics step|tracking]
//   --jobs J --out RESULTS.csv [--resume] [--journal FILE]
// One row per run, in a fixed order whatever J or the number of MPI ranks; a failed
// run is a row saying why. The diagram is read and compiled once; each run re-creates
// only its blocks. Under mpirun/srun the runs spread over the ranks (docs/cluster.md);
// finished runs go to a journal that --resume continues.
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <set>

#include "framework/cluster/cluster_sweep.h"
#include "framework/studies/batch.h"
#include "framework/error.h"
#include "framework/studies/run_metrics.h"
#include "framework/text.h"
#include "framework/studies/sweep.h"
#include "framework/io/output_files.h"
#include "framework/io/plot.h"
#include "tools/cli/commands.h"
#include "tools/cli/interrupts.h"
#include "tools/cli/run_support.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {

struct SweepArgs {
  DiagramArgs input;
  std::vector<std::string> grid, dists;
  int monte_carlo = 0;
  std::uint64_t seed = 1;
  MetricArgs metrics;
  int jobs = 0;
  SimulationOverrides sim;
  std::string output_times, out, journal;
  std::string keep_runs, runs_format = "csv", plot, plot_signal;
  bool quiet = false, resume = false;
};

// The sweep the options describe; InputError for a name swept twice or options that
// do not go together.
SweepSpec sweep_spec(const SweepArgs& a, bool seed_given) {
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
  if (!a.metrics.set.empty()) for_option("--metrics", [&] { metric_set(a.metrics.set); });
  spec.metrics = a.metrics.set;
  spec.signal = a.metrics.signal;
  spec.reference = a.metrics.reference;
  spec.ref_value = a.metrics.ref_value;
  spec.step_time = a.metrics.step_time;
  spec.jobs = a.jobs;
  spec.simulation = a.sim;
  if (!a.output_times.empty()) spec.simulation.output_times = parse_number_list(a.output_times, "--output-times");
  spec.simulation.progress = false;
  spec.keep_runs_dir = a.keep_runs;
  spec.keep_runs_format = a.runs_format;
  if (!a.plot.empty() && (a.keep_runs.empty() || a.runs_format != "csv"))
    throw InputError("--plot '" + a.plot + "': the family of runs is drawn from the kept CSVs: give --keep-runs DIR "
                     "(with --runs-format csv)");
  return spec;
}

// The family of runs in one plot: the column `signal` of every kept run that
// finished, each labelled with the values it set.
void plot_family(const SweepSpec& spec, const std::vector<SweepRow>& rows, const DiagramTemplate& diagram,
                 const std::string& png, std::string signal) {
  const auto& logged = diagram.log_columns();
  if (signal.empty() && !logged.empty()) signal = logged.front();
  PlotSpec plot;
  plot.png = png;
  plot.title = diagram.name() + ": " + signal + " over " + std::to_string(rows.size()) + " runs";
  PlotPanel panel;
  panel.y_label = signal;
  for (const auto& r : rows) {
    if (r.status != "ok" && r.status != "failed") continue;
    std::string label;
    for (const auto& [name, value] : r.run.values) label += (label.empty() ? "" : ", ") + name + "=" + value;
    panel.series.push_back({signal, label.empty() ? "run " + std::to_string(r.run.index) : label,
                            kept_run_path(spec, r.run.index)});
  }
  if (panel.series.empty()) return;
  plot.csv = panel.series.front().csv;
  plot.panels.push_back(std::move(panel));
  plot_csv(plot);
}

// InputError unless the diagram has every swept parameter and logs what the metrics read.
void check_against_diagram(const SweepSpec& spec, const SweepArgs& a, const DiagramTemplate& diagram) {
  for (size_t i = 0; i < spec.grid.size(); ++i) require_parameter(diagram, spec.grid[i].name, "--grid", a.grid[i]);
  for (size_t i = 0; i < spec.distributions.size(); ++i)
    require_parameter(diagram, spec.distributions[i].name, "--dist", a.dists[i]);
  const auto& logged = diagram.log_columns();
  if (!a.plot_signal.empty() && std::find(logged.begin(), logged.end(), a.plot_signal) == logged.end())
    throw InputError("--plot-signal '" + a.plot_signal + "' is not a logged column (columns: " + join(logged) + ")");
  if (spec.metrics.empty()) return;
  const MetricRequest request = for_option("--metrics " + spec.metrics, [&] {
    return resolve_metric_columns({spec.metrics, spec.signal, spec.reference, spec.ref_value, spec.step_time}, logged);
  });
  for (const auto& column : {request.signal, request.reference})
    if (!column.empty() && std::find(logged.begin(), logged.end(), column) == logged.end())
      throw InputError("--metrics " + spec.metrics + " needs a logged column '" + column + "' (columns: " +
                       join(logged) + "; choose with --signal and --ref)");
}

// The one-paragraph summary (and a line per run that did not succeed).
void print_summary(const std::string& name, const cluster::ClusterSweepResult& result, double wall,
                   double load_seconds, const std::string& out) {
  const std::vector<SweepRow>& rows = result.rows;
  int threads = std::min<int>(result.threads, static_cast<int>(std::max<size_t>(1, rows.size())));
  size_t ok = 0, failed = 0, errors = 0, cut = 0;
  for (const auto& r : rows)
    (r.status == "ok" ? ok : r.status == "failed" ? failed : r.status == "interrupted" ? cut : errors)++;
  std::string ranks = result.ranks > 1 ? std::to_string(result.ranks) + " ranks, " : "";
  std::string resumed =
      result.resumed ? " (" + std::to_string(result.resumed) + " resumed from the journal)" : "";
  double computed = static_cast<double>(rows.size() - result.resumed);
  std::cout << "sweep: " << name << ", " << rows.size() << " runs (" << ok << " ok, " << failed
            << " solver failures, " << errors << " bad input" << (cut ? ", " + std::to_string(cut) + " interrupted" : "")
            << ") on " << ranks << threads << " thread"
            << (threads == 1 ? "" : "s") << resumed << " in " << std::fixed << std::setprecision(2) << wall << " s, "
            << std::setprecision(1) << (wall > 0 ? computed / wall : 0.0) << " runs/s (load and compile once: "
            << std::setprecision(4) << load_seconds << " s) -> " << out << "\n"
            << std::defaultfloat;
  for (const auto& r : rows)
    if (r.status != "ok" && r.status != "interrupted") std::cout << "  run " << r.run.index << ": " << r.status << ": " << r.message << "\n";
}

int sweep(const SweepArgs& a, bool seed_given) {
  InterruptHandlers handlers;  // SIGINT/SIGTERM: finished runs kept, the journal left for --resume
  using Clock = std::chrono::steady_clock;
  const SweepSpec spec = sweep_spec(a, seed_given);
  auto load_start = Clock::now();
  const LoadOptions base = a.input.load_options();
  auto diagram = DiagramTemplate::load(a.input.diagram, base);
  double load_seconds = std::chrono::duration<double>(Clock::now() - load_start).count();
  check_against_diagram(spec, a, *diagram);

  std::string out = a.out.empty() ? default_output_path(a.input.diagram, "_sweep.csv") : a.out;
  if (!a.plot.empty()) checked_output_target(a.plot);  // a plot that could not be written fails before the runs
  cluster::ClusterSweepOptions distribution;
  distribution.csv = out;
  distribution.journal = a.journal.empty() ? out + ".journal" : a.journal;
  distribution.identity = cluster::sweep_identity(*diagram, spec, base.overrides);
  distribution.resume = a.resume;
  cluster::Session session;  // MPI when mpirun or srun started us
  bool terminal = session.is_root() && stderr_is_terminal() && !a.quiet;
  auto started = Clock::now();
  // Called on rank 0 one row at a time (WorkPool absorbs under its lock): no lock here.
  cluster::ClusterSweepResult result =
      cluster::run_cluster_sweep(session, *diagram, spec, distribution, [&](size_t done, size_t n) {
        if (!terminal) return;
        std::fprintf(stderr, "\rsweep: %zu/%zu runs", done, n);
        std::fflush(stderr);
      });
  double wall = std::chrono::duration<double>(Clock::now() - started).count();
  if (terminal) std::fprintf(stderr, "\r%40s\r", "");
  if (session.is_root() && !a.quiet) print_summary(diagram->name(), result, wall, load_seconds, out);
  if (result.interrupted) {
    std::cerr << "blocksim: sweep interrupted (" << signal_name(result.interrupted) << "): " << out
              << " has the finished runs; continue with --resume (journal " << distribution.journal << ")\n";
    return interrupted_exit_code(result.interrupted);
  }
  if (session.is_root() && !a.plot.empty()) plot_family(spec, result.rows, *diagram, a.plot, a.plot_signal);
  return 0;
}

}  // namespace

Action add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand("sweep", "run a diagram over a parameter grid or Monte Carlo samples, in parallel");
  add_diagram_options(*sub, a->input, " in every run");
  sub->add_option("--grid", a->grid, "sweep a parameter over values: NAME=V1,V2,... (repeatable: every combination)");
  sub->add_option("--monte-carlo", a->monte_carlo, "number of random samples (per grid point)")
      ->check(CLI::Range(0, static_cast<int>(kMaxSweepRuns)));
  sub->add_option("--dist", a->dists, "sampled parameter: NAME=normal(MU,SIGMA) or NAME=uniform(LO,HI) (repeatable)");
  CLI::Option* seed = sub->add_option("--seed", a->seed, "seed of the Monte Carlo samples (default 1)");
  add_metric_options(*sub, a->metrics, ", per run");
  sub->add_option("--jobs,-j", a->jobs, "parallel runs (default: one per core)")->check(CLI::Range(0, 1024));
  add_simulation_options(*sub, a->sim, a->output_times);
  sub->add_option("--out", a->out, "results CSV (default out/<diagram>_sweep.csv)");
  sub->add_flag("--resume", a->resume, "continue an interrupted sweep from its journal: run only what is missing");
  sub->add_option("--journal", a->journal, "journal of finished runs (default RESULTS.csv.journal; removed when done)");
  sub->add_option("--keep-runs", a->keep_runs, "keep every run's time series in DIR as run_NNNN.csv (or --runs-format)");
  sub->add_option("--runs-format", a->runs_format, "format of the kept runs: csv, h5 or mat (default csv)")
      ->check(CLI::IsMember({"csv", "h5", "mat"}));
  sub->add_option("--plot", a->plot, "PNG of the family of runs: --plot-signal of every kept run (needs --keep-runs)");
  sub->add_option("--plot-signal", a->plot_signal, "logged column the family plot draws (default the first logged)");
  sub->add_flag("--quiet,-q", a->quiet, "print nothing on success");
  return [a, seed]() { return sweep(*a, seed->count() > 0); };
}

}  // namespace blocksim::cli
