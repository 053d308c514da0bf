// Pieces shared by the commands that run diagrams: option parsing, the JSON summary,
// the printed summary, the metrics of a result as JSON.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "framework/error.h"
#include "framework/studies/run_metrics.h"
#include "framework/studies/runner.h"

namespace blocksim::cli {

// f(); an InputError from it comes out again with "OPTION: " before its message, so
// the engine's errors, in its own words, say which option they are about.
template <typename F>
auto for_option(const std::string& option, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(e.where(), option + ": " + e.message());
  }
}

// "NAME=VALUE" pairs; InputError for a malformed one.
std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets);
// "0.4,4,40" -> numbers; InputError naming the option otherwise.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);
// "T0:T1" -> {T0, T1} (finite, T0 < T1); InputError naming --plot-range otherwise.
std::pair<double, double> parse_plot_range(const std::string& text);
// out/<diagram stem><ext>
std::string default_output_path(const std::string& diagram, const std::string& ext);

// A finite number > 0 (CLI11's PositiveNumber lets NaN through: NaN <= 0 is false).
CLI::Validator finite_positive();

// Where a command prints its report: std::cout, or a stream that discards it for
// --quiet ("print nothing on success"; warnings and errors still go to std::cerr).
std::ostream& report_stream(bool quiet);

void add_simulation_options(CLI::App& app, SimulationOverrides& sim, std::string& output_times);

// --metrics step|tracking, --signal, --ref, --ref-value and --step-time (names left
// out are found: resolve_metric_columns); `where` (", per run") goes into the help.
using MetricArgs = MetricRequest;  // set "" for none
void add_metric_options(CLI::App& app, MetricArgs& m, const std::string& where = "");

nlohmann::json summary_json(const RunOutcome& outcome);
// The requested figures (framework/studies/run_metrics.h) as JSON: time figures
// keyed NAME_s, a figure that does not exist null, with what they were measured
// against (signal, reference or ref_value, step_time_s, step_from). InputError
// naming --metrics and the options that choose.
nlohmann::json metrics_json(const SimulationResult& r, const MetricArgs& request);
// The same from `measure` (measure_metrics, or a MetricSink's report of a streamed run).
nlohmann::json metrics_json(const std::string& set, const std::function<MetricReport()>& measure);
void print_summary(std::ostream& out, const RunOutcome& outcome, const std::string& csv,
                   const nlohmann::json& metrics);

}  // namespace blocksim::cli
