// Pieces shared by the commands that run diagrams: option parsing, the JSON summary,
// the printed summary, metrics of a result.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "framework/studies/runner.h"

namespace blocksim::cli {

// "NAME=VALUE" pairs; InputError for a malformed one.
std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets);
// "0.4,4,40" -> numbers; InputError naming the option otherwise.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);
// out/<diagram stem><ext>
std::string default_output_path(const std::string& diagram, const std::string& ext);

// A finite number > 0 (CLI11's PositiveNumber lets NaN through: NaN <= 0 is false).
CLI::Validator finite_positive();

void add_simulation_options(CLI::App& app, SimulationOverrides& sim, std::string& output_times);

nlohmann::json summary_json(const RunOutcome& outcome);
// kind "step": step metrics of `signal` against the final value of `ref`;
// "tracking": RMSE (and ISE/IAE/ITAE) of ref - signal. InputError for absent columns.
nlohmann::json compute_metrics(const SimulationResult& r, const std::string& kind, const std::string& signal,
                               const std::string& ref);
void print_summary(std::ostream& out, const RunOutcome& outcome, const std::string& csv,
                   const nlohmann::json& metrics);

}  // namespace blocksim::cli
