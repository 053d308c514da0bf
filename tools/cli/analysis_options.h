// What `blocksim trim`, `linearize` and `bode` share: the diagram and its parameter
// overrides, the operating point (the diagram's initial state, an --initial file,
// or a simulation snapshot at --at-time) and the analysis points.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "framework/analysis/linear_model.h"
#include "framework/analysis/linearizer.h"
#include "framework/analysis/operating_point.h"
#include "framework/loader/xml_loader.h"

namespace blocksim::cli {

struct AnalysisArgs {
  std::string diagram;
  std::vector<std::string> sets, params;
  std::string initial;             // operating-point file
  std::optional<double> at_time;   // snapshot time
  std::string jacobian = "auto";
  analysis::AnalysisPoints points;
};

// --set, --params, --initial, --at-time, --jacobian (and the diagram).
void add_operating_point_options(CLI::App& app, AnalysisArgs& args);
// --input, --output, --open.
void add_analysis_point_options(CLI::App& app, AnalysisArgs& args);

// The diagram as loaded with the overrides (each call loads it afresh: compiling
// consumes a diagram).
LoadedDiagram load_for_analysis(const AnalysisArgs& args);
// The operating point the options name.
analysis::OperatingPoint operating_point(const AnalysisArgs& args);
// Loads, finds the operating point and linearises.
analysis::LinearModel linearize_from(const AnalysisArgs& args);

// A number for JSON: inf and NaN (which JSON lacks) as the strings "inf", "-inf", "nan".
nlohmann::json json_number(double v);
// Poles, zeros per pair and DC gain, as linearize and bode print them.
void print_linear_summary(std::ostream& out, const analysis::LinearModel& m);
// Names, units, A-D, poles, zeros and DC gain as JSON (linearize_command.cpp).
nlohmann::json linear_model_json(const analysis::LinearModel& m);
// "-1.5", "-2 +- 3j"
std::string complex_text(std::complex<double> z);

}  // namespace blocksim::cli
