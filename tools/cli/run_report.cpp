#include "tools/cli/run_report.h"

#include <cmath>
#include <sstream>

#include "framework/studies/diagram_view.h"
#include "tools/cli/run_support.h"

namespace blocksim::cli {

namespace {

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string json_text(const nlohmann::json& value) {
  if (value.is_null()) return "-";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) return number_text(value.get<double>());
  return value.dump();
}

// A JSON object's members as NAME | VALUE rows.
ReportTable members_table(const std::string& caption, const nlohmann::json& object) {
  ReportTable table{caption, {"name", "value"}, {}};
  for (const auto& [name, value] : object.items()) table.rows.push_back({name, json_text(value)});
  return table;
}

std::string where_text(const SourceLocation& where) {
  return where.file.empty() ? "" : where.file + ":" + std::to_string(where.line);
}

ReportTable events_table(const SimulationResult& r) {
  ReportTable table{"Zero crossings (" + std::to_string(r.events.size()) + ")", {"time [s]", "block", "surface", "direction"}, {}};
  for (size_t k = 0; k < r.events.size() && k < kReportMaxEvents; ++k) {
    const auto& e = r.events[k];
    table.rows.push_back({number_text(e.time), e.block, e.surface, e.direction > 0 ? "rising" : "falling"});
  }
  if (r.events.size() > kReportMaxEvents)
    table.caption += ": the first " + std::to_string(kReportMaxEvents) + " (run --events FILE.csv for all)";
  return table;
}

}  // namespace

ReportTable parameters_table(const std::vector<ParameterRecord>& parameters) {
  ReportTable table{"Parameters", {"parameter", "value", "unit", "expression", "set by", "where", "doc"}, {}};
  for (const auto& p : parameters) {
    const std::string name = p.scope.empty() ? p.name : p.scope + "/" + p.name;
    table.rows.push_back({name, std::isnan(p.value) ? "unused" : number_text(p.value), p.unit, p.text, p.origin,
                          where_text(p.set_at), p.doc});
  }
  return table;
}

ReportRun report_run(const RunOutcome& outcome, const std::vector<ParameterRecord>& parameters,
                     const nlohmann::json& metrics, std::string drawing_svg) {
  ReportRun run;
  run.heading = outcome.diagram_name;
  run.source = outcome.file;
  run.drawing_svg = std::move(drawing_svg);
  run.tables.push_back(parameters_table(parameters));
  const nlohmann::json summary = summary_json(outcome);
  if (summary.contains("failure"))
    run.tables.push_back(members_table("The solver failed", summary["failure"]));
  if (!metrics.is_null()) run.tables.push_back(members_table("Metrics", metrics));
  run.tables.push_back(members_table("Simulation", summary["simulation"]));
  run.tables.push_back(members_table("Solver statistics", summary["solver"]));
  run.tables.push_back(members_table("Events", summary["events"]));
  run.tables.push_back(members_table("Wall time [s]", summary["wall_s"]));
  if (!outcome.result.events.empty()) run.tables.push_back(events_table(outcome.result));
  run.result = &outcome.result;
  run.units = outcome.units;
  return run;
}

const std::string& DrawingCache::svg_of(const std::string& diagram_file, const LoadOptions& load) {
  auto [at, fresh] = drawn_.emplace(diagram_file, "");
  if (fresh) at->second = diagram_svg(load_diagram_graph(diagram_file, load));
  return at->second;
}

}  // namespace blocksim::cli
