// blocksim run DIAGRAM.xml: simulate, streaming the rows to the output (CSV, HDF5 or
// MAT by its extension) as they are computed, optionally a JSON summary, an event
// log, a PNG plot (drawn from the min/max envelope per pixel column) and metrics.
// SIGINT/SIGTERM keep the rows so far in a complete output and exit 130/143.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/io/envelope.h"
#include "framework/io/output_files.h"
#include "framework/io/parameter_file.h"
#include "framework/io/plot.h"
#include "framework/io/run_file_writer.h"
#include "framework/studies/diagram_template.h"
#include "framework/studies/metric_sink.h"
#include "framework/studies/run_metrics.h"
#include "framework/studies/runner.h"
#include "tools/cli/commands.h"
#include "tools/cli/exit_codes.h"
#include "tools/cli/interrupts.h"
#include "tools/cli/run_report.h"
#include "tools/cli/run_support.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {

struct RunArgs {
  DiagramArgs input;
  std::string initial;
  SimulationOverrides sim;
  std::string output_times;
  std::string out, json, plot, events, plot_range, report;
  MetricArgs metrics;
  bool quiet = false, progress = false, units_row = false;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Runs of up to this many rows are reported from every row (the report reduces them
// to its own envelope); longer ones from a min/max envelope gathered while they run,
// so --report keeps memory bounded as the streamed output does.
constexpr std::size_t kReportKeepsEveryRowUpTo = 100000;
// --metrics keeps the columns it reads (24 bytes a row) up to this many rows, for
// the figures that cannot be streamed (framework/studies/metric_sink.h).
constexpr std::size_t kMetricsKeepRowsUpTo = 100000;

// The parameters of every scope with where each was set (DiagramTemplate), the
// drawing, the summary's figures and the plots of `rows` (the streamed run kept none).
void write_report(std::ostream& out, const RunOutcome& outcome, const SimulationResult& rows, const LoadOptions& load,
                  const nlohmann::json& metrics) {
  const auto parameters = DiagramTemplate::load(outcome.file, load)->parameter_table();
  DrawingCache drawings;
  HtmlReport report{outcome.diagram_name + ": blocksim run", {}, {}};
  report.runs.push_back(report_run(outcome, parameters, metrics, drawings.svg_of(outcome.file, load)));
  report.runs.back().result = &rows;
  write_html_report(out, report);
}

// One `run`: the outputs claimed before the solve, the rows streamed during it, the
// files finished, the plot drawn and everything committed together at the end.
class RunCommand {
 public:
  explicit RunCommand(const RunArgs& a) : a_(a) {}
  int execute();

 private:
  RunRequest request() const;
  void resolve_metric_columns_before_the_solve();
  void open_outputs();
  void finish_outputs();
  void draw_plot();
  RowSink* report_sink();
  void note_interrupt(const std::string& phase);
  void phase(const std::string& what) const;
  int report() const;

  const RunArgs& a_;
  LoadedRun run_;
  std::string out_path_;
  OutputSet outputs_;
  AtomicFile* out_file_ = nullptr;
  AtomicFile* events_file_ = nullptr;
  AtomicFile* json_file_ = nullptr;
  std::unique_ptr<RunFileWriter> writer_;
  std::unique_ptr<EnvelopeSink> envelope_;
  AtomicFile* report_file_ = nullptr;
  SimulationResult report_rows_;  // every row (short runs) or the envelope's rows
  std::unique_ptr<RowSink> report_sink_;
  const EnvelopeSink* report_envelope_ = nullptr;  // report_sink_'s, or envelope_ when it serves both
  std::string plot_target_;
  MetricRequest metric_request_;  // with the columns found
  std::unique_ptr<MetricSink> metric_sink_;  // the figures, as the rows stream
  nlohmann::json metrics_;
  std::string metrics_error_;  // the metrics could not be measured after the run
};

RunRequest RunCommand::request() const {
  RunRequest request;
  request.diagram = a_.input.diagram;
  request.load = a_.input.load_options();
  request.simulation = a_.sim;
  if (!a_.initial.empty()) request.simulation.initial_values = read_parameter_file(a_.initial).states;
  if (!a_.output_times.empty()) request.simulation.output_times = parse_number_list(a_.output_times, "--output-times");
  request.simulation.progress = a_.progress || (::isatty(STDERR_FILENO) != 0 && !a_.quiet);
  return request;
}

// The columns --metrics reads, named or found by resolve_metric_columns' rule: a
// --signal or --ref that names no logged column, or a diagram where the rule finds
// none, is bad input found before the solve, in the words metrics_json would use.
void RunCommand::resolve_metric_columns_before_the_solve() {
  SimulationResult shape;  // the run's columns, no rows
  shape.columns.push_back("time");
  for (const auto& c : run_.model->log_columns()) shape.columns.push_back(c);
  metric_request_ = for_option("--metrics " + a_.metrics.set, [&] {
    try {
      MetricRequest request = resolve_metric_columns(a_.metrics, shape.columns);
      for (const auto& column : {request.signal, request.reference})
        if (!column.empty()) logged_column(shape, column, "the " + a_.metrics.set + " metrics");
      // A given step outside the record is known now too, in MetricSink's words.
      const OutputGrid grid(run_.outcome.options);
      check_step_in_record(request.step_time, grid[0], grid[grid.size() - 1]);
      return request;
    } catch (const InputError& e) {
      throw InputError(e.where(), e.message() + " (choose with --signal, --ref, --ref-value, --step-time)");
    }
  });
}

void RunCommand::open_outputs() {
  out_path_ = a_.out.empty() ? default_output_path(a_.input.diagram, ".csv") : a_.out;
  const RunFileFormat format = run_file_format(out_path_);
  if (a_.units_row && format != RunFileFormat::Csv)
    throw InputError("--units-row: only a CSV output has a header row (HDF5 and MAT files carry the units)");
  // Every output is written under a temporary name and all are renamed together at
  // the end: a failing JSON or plot leaves no CSV behind (framework/io/output_files.h).
  out_file_ = &outputs_.add(out_path_, atomic_writer_for(format));
  events_file_ = a_.events.empty() ? nullptr : &outputs_.add(a_.events);
  json_file_ = a_.json.empty() ? nullptr : &outputs_.add(a_.json);
  report_file_ = a_.report.empty() ? nullptr : &outputs_.add(a_.report);
  if (!a_.plot.empty()) {
    plot_target_ = outputs_.claim(a_.plot);
    const SimulationOptions& o = run_.outcome.options;
    auto [from, to] = a_.plot_range.empty() ? std::pair{o.t0, o.t_end} : parse_plot_range(a_.plot_range);
    // Over the whole run the report's envelope of a long run (finer) is the plot's too.
    const bool shared = report_file_ && a_.plot_range.empty() && OutputGrid(o).size() > kReportKeepsEveryRowUpTo;
    envelope_ = std::make_unique<EnvelopeSink>(from, to, shared ? std::max<std::size_t>(PlotSpec{}.width, kPlotColumns)
                                                                : static_cast<std::size_t>(PlotSpec{}.width));
  }
  RunFileOptions options;
  options.units_row = a_.units_row;
  options.expected_rows = OutputGrid(run_.outcome.options).size();
  writer_ = make_run_file_writer(format, *out_file_, options);
}

void RunCommand::phase(const std::string& what) const {
  if (!a_.progress) return;
  std::fprintf(stderr, "blocksim: progress: %s\n", what.c_str());
  std::fflush(stderr);
}

void RunCommand::note_interrupt(const std::string& phase) {
  if (run_.outcome.interrupted || !interrupt_requested()) return;
  run_.outcome.interrupted = interrupt_signal();
  run_.outcome.interrupted_phase = phase;
}

// The output completed (with the summary so far as its attributes), the event log.
// A signal here does not cut the file short: it is finished, then honoured.
void RunCommand::finish_outputs() {
  const auto start = Clock::now();
  phase("writing " + out_path_);
  writer_->close({{"summary", summary_json(run_.outcome).dump()}});
  writer_.reset();
  out_file_->finish();
  if (events_file_) write_events_csv(events_file_->stream(), run_.outcome.result);
  run_.outcome.write_seconds = seconds_since(start);
  note_interrupt("write");
}

// The plot from the envelope; an interrupt kills gnuplot and leaves no plot.
void RunCommand::draw_plot() {
  if (!envelope_ || run_.outcome.interrupted || run_.outcome.result.rows() < 2) return;
  const auto start = Clock::now();
  phase("plotting " + a_.plot);
  AtomicFile reduced(plot_target_ + ".envelope.csv");  // never published: removed when it goes
  envelope_->write_csv(reduced.stream());
  reduced.finish();
  PlotSpec spec = default_plot(reduced.temporary_path(), plot_target_, run_.outcome.diagram_name,
                               envelope_->columns(), run_.outcome.units);
  if (!a_.plot_range.empty())
    for (auto& panel : spec.panels) panel.x_range = parse_plot_range(a_.plot_range);
  try {
    plot_csv(spec);
  } catch (const Interrupted&) {
    note_interrupt("plot");
  }
  run_.outcome.plot_seconds = seconds_since(start);
}

// What --report plots: every row of a short run, the min/max envelope of a long one
// (the plot's, when it has one over the whole run); null when the plot's sink serves.
RowSink* RunCommand::report_sink() {
  const SimulationOptions& o = run_.outcome.options;
  if (OutputGrid(o).size() <= kReportKeepsEveryRowUpTo) {
    report_sink_ = std::make_unique<ColumnsSink>(report_rows_, run_.model->log_columns());
    return report_sink_.get();
  }
  if (envelope_ && a_.plot_range.empty()) {
    report_envelope_ = envelope_.get();
    return nullptr;
  }
  report_sink_ = std::make_unique<EnvelopeSink>(o.t0, o.t_end, kPlotColumns);
  report_envelope_ = static_cast<EnvelopeSink*>(report_sink_.get());
  return report_sink_.get();
}

int RunCommand::execute() {
  InterruptHandlers handlers;
  run_ = load_run(request());
  if (!a_.metrics.set.empty()) {
    for_option("--metrics", [&] { metric_set(a_.metrics.set); });
    resolve_metric_columns_before_the_solve();
  }
  open_outputs();
  std::vector<RowSink*> sinks{writer_.get()};
  if (envelope_) sinks.push_back(envelope_.get());
  if (!a_.metrics.set.empty()) {
    const OutputGrid grid(run_.outcome.options);
    metric_sink_ = std::make_unique<MetricSink>(metric_request_, grid[grid.size() - 1], kMetricsKeepRowsUpTo);
    sinks.push_back(metric_sink_.get());
  }
  if (report_file_)
    if (RowSink* sink = report_sink()) sinks.push_back(sink);
  simulate_run(run_, sinks);
  const SimulationResult& r = run_.outcome.result;
  if (!a_.metrics.set.empty() && !r.failure && !r.interrupted) {
    try {
      metrics_ = metrics_json(a_.metrics.set, [&] { return metric_sink_->report(); });
    } catch (const InputError& e) {
      // Found only after the solve (a long run's figures that need rows it did not
      // keep): the rows are the run's own and are written; the exit code says the
      // metrics asked for were not measured.
      metrics_error_ = e.what();
    }
  }
  finish_outputs();
  draw_plot();
  if (json_file_) {
    nlohmann::json summary = summary_json(run_.outcome);
    if (!metrics_.is_null()) summary["metrics"] = metrics_;
    if (!metrics_error_.empty()) summary["metrics"] = nlohmann::json{{"error", metrics_error_}};
    json_file_->stream() << summary.dump(2) << "\n";
  }
  if (report_file_) {
    if (report_envelope_) {
      report_rows_.values = report_envelope_->reduced_rows();
      report_rows_.columns = report_envelope_->columns();
    }
    write_report(report_file_->stream(), run_.outcome, report_rows_, a_.input.load_options(), metrics_);
  }
  outputs_.commit();
  return report();
}

int RunCommand::report() const {
  const RunOutcome& o = run_.outcome;
  const SimulationResult& r = o.result;
  if (!a_.quiet) print_summary(std::cout, o, out_path_, metrics_);
  for (const auto& w : r.warnings) std::cerr << o.file << ": warning: " << w << "\n";
  if (o.interrupted) {
    std::cerr << "blocksim: interrupted (" << signal_name(o.interrupted) << ") during the " << o.interrupted_phase
              << " at t = " << r.end_time << " s: the " << r.rows() << " rows computed are in " << out_path_
              << (o.interrupted_phase == "plot" ? " (no plot)" : "") << "\n";
    return interrupted_exit_code(o.interrupted);
  }
  if (r.failure) {
    const RunFileFormat format = run_file_format(out_path_);
    const char* kind = format == RunFileFormat::Csv ? "CSV" : format == RunFileFormat::Hdf5 ? "HDF5 file" : "MAT file";
    std::cerr << o.file << ": error: solver failed at t = " << r.failure_time << ": " << *r.failure << "\n  the "
              << kind << " keeps the " << r.rows() << " rows computed before the failure: " << out_path_ << "\n";
    return kExitSolverFailure;
  }
  if (!metrics_error_.empty()) {
    std::cerr << o.file << ": error: " << metrics_error_ << "\n  the run's outputs are written: " << out_path_ << "\n";
    return kExitBadInput;
  }
  return 0;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run_app = app.add_subcommand("run", "simulate a diagram and write its logged signals (CSV, HDF5 or MAT)");
  add_diagram_options(*run_app, args->input);
  run_app->add_option("--initial", args->initial,
                      "initial states by name from an operating-point file (as `trim --out` writes)")
      ->check(CLI::ExistingFile);
  add_simulation_options(*run_app, args->sim, args->output_times);
  run_app->add_option("--out", args->out,
                      "output file, by its extension: .csv (default out/<diagram>.csv), .h5 (HDF5), .mat (MATLAB)");
  run_app->add_flag("--units-row", args->units_row, "CSV: a second header line with each column's unit");
  run_app->add_option("--json", args->json, "JSON summary: parameters, solver statistics, wall times, metrics");
  run_app->add_option("--events", args->events, "event log CSV: time, block, surface, direction of every zero crossing");
  run_app->add_option("--plot", args->plot, "PNG plot of the logged signals (gnuplot; min/max per pixel column)");
  run_app->add_option("--plot-range", args->plot_range, "time span of the plot, T0:T1 [s] (default the whole run)");
  run_app->add_option("--report", args->report,
                      "one self-contained HTML page: the drawing, parameters, solver statistics, events, metrics "
                      "and interactive plots (docs/seeing.md)");
  run_app->add_flag("--progress", args->progress,
                    "progress lines on stderr even when it is not a terminal (a terminal always gets one line)");
  add_metric_options(*run_app, args->metrics);
  run_app->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  return [args]() { return RunCommand(*args).execute(); };
}

}  // namespace blocksim::cli
