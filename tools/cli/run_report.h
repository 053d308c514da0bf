// The HTML report of `blocksim run --report` and `reproduce-paper --report`
// (framework/io/html_report.h): one run as a report section, from its outcome, the
// JSON summary the CLI prints, and its diagram's drawing.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "framework/io/html_report.h"
#include "framework/loader/xml_loader.h"
#include "framework/studies/runner.h"

namespace blocksim::cli {

inline constexpr size_t kReportMaxEvents = 500;  // rows of the events table; the rest counted

// The parameters with value, unit, expression and where each was set.
ReportTable parameters_table(const std::vector<ParameterRecord>& parameters);

// The section of one run: `parameters` (every scope: DiagramTemplate::parameter_table,
// or the outcome's own top-level ones), the summary's simulation, solver, events and
// wall-time figures, the zero crossings, `metrics` (summary_json's "metrics", may be
// null), and `drawing_svg`. The section keeps a pointer to outcome.result.
ReportRun report_run(const RunOutcome& outcome, const std::vector<ParameterRecord>& parameters,
                     const nlohmann::json& metrics, std::string drawing_svg);

// Draws each diagram file once (the runs of a study share a few diagrams).
class DrawingCache {
 public:
  const std::string& svg_of(const std::string& diagram_file, const LoadOptions& load);

 private:
  std::map<std::string, std::string> drawn_;
};

}  // namespace blocksim::cli
