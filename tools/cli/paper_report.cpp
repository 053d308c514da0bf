#include "tools/cli/paper_report.h"

#include <set>
#include <sstream>

#include "tools/cli/run_report.h"

namespace blocksim::cli {

namespace {

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

std::string fixed(const std::optional<double>& value, int digits) { return value ? fixed(*value, digits) : "-"; }

ReportTable table2(const std::string& gains, const paper::Study& s) {
  ReportTable t{"Table 2 (" + gains + " gains): step responses (E2)",
                {"ML [kg]", "controller", "rise time [s]", "settling time [s]", "overshoot [%]", "steady-state error [mm]"},
                {}};
  for (const auto& row : s.table2)
    t.rows.push_back({paper::key(row.ML), row.controller, fixed(row.m.rise_time, 3), fixed(row.m.settling_time, 3),
                      fixed(row.m.overshoot_percent, 2), fixed(1e3 * row.m.steady_state_error, 3)});
  return t;
}

ReportTable table3(const std::string& gains, const paper::Study& s) {
  ReportTable t{"Table 3 (" + gains + " gains): tracking RMSE (E3)",
                {"ML [kg]", "f [Hz]", "cascade RMSE [mm]", "PID RMSE [mm]"}, {}};
  for (const auto& row : s.table3)
    t.rows.push_back({paper::key(row.ML), paper::key(row.f), fixed(row.rmse_cascade_mm, 3), fixed(row.rmse_pid_mm, 3)});
  return t;
}

}  // namespace

HtmlReport paper_report(const std::vector<std::pair<std::string, paper::Study>>& studies) {
  HtmlReport report{"blocksim reproduce-paper", {}, {}};
  DrawingCache drawings;
  std::set<std::string> drawn;
  for (const auto& [gains, study] : studies) {
    report.tables.push_back(table2(gains, study));
    report.tables.push_back(table3(gains, study));
    for (const auto& run : study.runs) {
      const RunOutcome& o = run.outcome;
      // One drawing per diagram file: the runs of a diagram differ in parameters only.
      std::string svg = drawn.insert(o.file).second ? drawings.svg_of(o.file, {}) : "";
      ReportRun section = report_run(o, o.parameters, nullptr, std::move(svg));
      section.heading = run.name + " (" + gains + " gains): " + run.experiment + ", " + run.controller;
      report.runs.push_back(std::move(section));
    }
  }
  return report;
}

}  // namespace blocksim::cli
