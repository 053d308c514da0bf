#include "framework/embed/blocksim.h"

#include <cstdio>

#include "framework/plugin.h"
#include "framework/studies/run_metrics.h"

namespace blocksim::embed {
namespace {

std::string column_list(const std::vector<std::string>& columns) {
  std::string list;
  for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c;
  return list;
}

std::map<std::string, double> statistics_of(const RunOutcome& o) {
  const SimulationResult& r = o.result;
  const SolverStats& s = r.stats;
  return {{"steps", s.steps},
          {"rhs_evals", s.rhs_evals},
          {"jac_evals", s.jac_evals},
          {"error_test_failures", s.error_test_failures},
          {"nonlinear_failures", s.nonlinear_failures},
          {"restarts", s.restarts},
          {"root_evals", s.root_evals},
          {"crossings", static_cast<double>(r.events.size())},
          {"sample_hits", static_cast<double>(r.sample_hits)},
          {"mode_repairs", static_cast<double>(r.mode_repairs)},
          {"load_s", o.load_seconds},
          {"solve_s", r.solve_seconds},
          {"jac_s", s.jac_seconds}};
}

}  // namespace

Result::Result(RunOutcome outcome) : outcome_(std::move(outcome)), statistics_(statistics_of(outcome_)) {
  const SimulationResult& r = outcome_.result;
  for (const auto& name : r.columns) columns_.emplace(name, r.column(name));
  if (r.failure) failure_ = Failure{r.failure_time, *r.failure};
}

const std::vector<double>& Result::column(const std::string& name) const {
  auto it = columns_.find(name);
  if (it == columns_.end())
    throw InputError("no logged column '" + name + "' (columns: " + column_list(column_names()) + ")");
  return it->second;
}

const std::string& Result::unit(const std::string& name) const {
  const auto& names = column_names();
  for (size_t c = 0; c < names.size() && c < outcome_.units.size(); ++c)
    if (names[c] == name) return outcome_.units[c];
  throw InputError("no logged column '" + name + "' (columns: " + column_list(names) + ")");
}

double Result::statistic(const std::string& name) const {
  auto it = statistics_.find(name);
  if (it != statistics_.end()) return it->second;
  std::vector<std::string> names;
  for (const auto& [n, v] : statistics_) names.push_back(n);
  throw InputError("no statistic '" + name + "' (there are: " + column_list(names) + ")");
}

std::map<std::string, std::optional<double>> Result::metrics(const std::string& kind, const std::string& signal,
                                                             const std::string& reference) const {
  metric_set(kind);  // InputError naming the sets for another kind
  if (rows() < 2) throw InputError("metrics need at least two rows, the run has " + std::to_string(rows()));
  const auto keyed = keyed_metric_values(kind, outcome_.result, signal, reference);
  return {keyed.begin(), keyed.end()};
}

Simulation Simulation::from_file(std::string path) {
  Simulation s;
  s.path_ = std::move(path);
  return s;
}

Simulation Simulation::from_string(std::string xml, std::string name) {
  Simulation s;
  s.path_ = std::move(name);
  s.xml_ = std::move(xml);
  return s;
}

Simulation& Simulation::set(const std::string& name, const std::string& value) {
  overrides_.emplace_back(name, value);
  return *this;
}

Simulation& Simulation::set(const std::string& name, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);  // round-trips exactly
  return set(name, std::string(text));
}

Result Simulation::run() const {
  RunRequest request;
  request.diagram = path_;
  if (xml_) request.text = *xml_;
  request.load.overrides = overrides_;
  request.simulation = options_;
  return Result(run_diagram(request));
}

void load_block_library(const std::string& file) { load_plugin(file); }

void load_block_libraries_from_search_path() { load_plugins_from_search_path(); }

}  // namespace blocksim::embed
