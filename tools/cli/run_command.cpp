// blocksim run DIAGRAM.xml: simulate, write the CSV (atomically), optionally a JSON
// summary, a PNG plot and performance metrics.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "framework/error.h"
#include "framework/studies/run_metrics.h"
#include "framework/io/output_files.h"
#include "framework/io/parameter_file.h"
#include "framework/io/plot.h"
#include "framework/studies/runner.h"
#include "tools/cli/commands.h"
#include "tools/cli/exit_codes.h"
#include "tools/cli/run_support.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {

struct RunArgs {
  DiagramArgs input;
  std::string initial;
  SimulationOverrides sim;
  std::string output_times;
  std::string out, json, plot, events;
  MetricArgs metrics;
  bool quiet = false;
};

int run(const RunArgs& a) {
  RunRequest request;
  request.diagram = a.input.diagram;
  request.load = a.input.load_options();
  request.simulation = a.sim;
  if (!a.initial.empty()) request.simulation.initial_values = read_parameter_file(a.initial).states;
  if (!a.output_times.empty()) request.simulation.output_times = parse_number_list(a.output_times, "--output-times");
  request.simulation.progress = ::isatty(STDERR_FILENO) != 0 && !a.quiet;
  if (!a.metrics.set.empty()) for_option("--metrics", [&] { metric_set(a.metrics.set); });

  RunOutcome outcome = run_diagram(request);
  const SimulationResult& r = outcome.result;
  std::string csv = a.out.empty() ? default_output_path(a.input.diagram, ".csv") : a.out;
  // Metrics first: a --signal or --ref that names no column is bad input (exit 2),
  // and bad input writes no file.
  nlohmann::json metrics;
  if (!a.metrics.set.empty() && !r.failure)
    metrics = metrics_json(r, a.metrics);
  // Every output is written under a temporary name and all are renamed together at
  // the end: a failing JSON or plot leaves no CSV behind (framework/io/output_files.h).
  OutputSet outputs;
  AtomicFile& csv_file = outputs.add(csv);
  AtomicFile* events_file = a.events.empty() ? nullptr : &outputs.add(a.events);
  AtomicFile* json_file = a.json.empty() ? nullptr : &outputs.add(a.json);
  const std::string plot = a.plot.empty() ? "" : outputs.claim(a.plot);
  const auto write_start = std::chrono::steady_clock::now();
  write_csv(csv_file.stream(), r);
  csv_file.finish();
  if (events_file) write_events_csv(events_file->stream(), r);
  outcome.write_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();
  if (json_file) {
    nlohmann::json summary = summary_json(outcome);
    if (!metrics.is_null()) summary["metrics"] = metrics;
    json_file->stream() << summary.dump(2) << "\n";
  }
  if (!a.plot.empty() && r.rows() > 1) {
    std::vector<std::string> columns(r.columns.begin(), r.columns.end());
    plot_csv(default_plot(csv_file.temporary_path(), plot, outcome.diagram_name, columns, outcome.units));
  }
  outputs.commit();
  if (!a.quiet) print_summary(std::cout, outcome, csv, metrics);
  for (const auto& w : r.warnings) std::cerr << outcome.file << ": warning: " << w << "\n";
  if (r.failure) {
    std::cerr << outcome.file << ": error: solver failed at t = " << r.failure_time << ": " << *r.failure
              << "\n  the CSV keeps the " << r.rows() << " rows computed before the failure: " << csv << "\n";
    return kExitSolverFailure;
  }
  return 0;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run_app = app.add_subcommand("run", "simulate a diagram and write its logged signals as CSV");
  add_diagram_options(*run_app, args->input);
  run_app->add_option("--initial", args->initial,
                      "initial states by name from an operating-point file (as `trim --out` writes)")
      ->check(CLI::ExistingFile);
  add_simulation_options(*run_app, args->sim, args->output_times);
  run_app->add_option("--out", args->out, "CSV file (default out/<diagram>.csv)");
  run_app->add_option("--json", args->json, "JSON summary: parameters, solver statistics, wall times, metrics");
  run_app->add_option("--events", args->events, "event log CSV: time, block, surface, direction of every zero crossing");
  run_app->add_option("--plot", args->plot, "PNG plot of the logged signals (gnuplot)");
  add_metric_options(*run_app, args->metrics);
  run_app->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  return [args]() { return run(*args); };
}

}  // namespace blocksim::cli
