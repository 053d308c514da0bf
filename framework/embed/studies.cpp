// Simulation::parameters, ::sweep and ::tune: the studies of blocksim.h.
#include "framework/embed/studies.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "framework/embed/blocksim.h"
#include "framework/studies/batch.h"
#include "framework/studies/run_metrics.h"
#include "framework/studies/score_log.h"
#include "framework/text.h"

namespace blocksim::embed {
namespace {

void require_parameter(const DiagramTemplate& diagram, const std::string& name, const std::string& what) {
  if (std::string why = diagram.unknown_parameter_reason(name); !why.empty())
    throw InputError(what + " '" + name + "': " + diagram.file() + ": " + why);
}

void require_column(const DiagramTemplate& diagram, const std::string& column, const std::string& what) {
  const auto& logged = diagram.log_columns();
  if (std::find(logged.begin(), logged.end(), column) == logged.end())
    throw InputError(what + " needs a logged column '" + column + "' in " + diagram.file() +
                     " (columns: " + join(logged) + ")");
}

void check_sweep(const SweepSpec& spec, const DiagramTemplate& diagram) {
  std::map<std::string, int> swept;
  for (const auto& name : swept_names(spec))
    if (++swept[name] > 1) throw InputError("sweep: " + name + " is swept twice (grid and distributions)");
  for (const auto& axis : spec.grid) {
    require_parameter(diagram, axis.name, "sweep grid");
    if (axis.values.empty()) throw InputError("sweep grid '" + axis.name + "': give at least one value");
  }
  for (const auto& d : spec.distributions) require_parameter(diagram, d.name, "sweep distribution");
  if (spec.monte_carlo > 0 && spec.distributions.empty())
    throw InputError("sweep: monte_carlo = " + std::to_string(spec.monte_carlo) + " needs distributions to sample");
  if (spec.monte_carlo == 0 && !spec.distributions.empty())
    throw InputError("sweep: distributions need the number of samples (monte_carlo = N)");
  if (spec.metrics.empty()) return;
  metric_set(spec.metrics);  // InputError for another set
  for (const auto& column : {spec.signal, spec.reference}) require_column(diagram, column, "metrics " + spec.metrics);
}

// "closed_loop_cascade(ML=5, Kv=10)", as `blocksim tune` labels an experiment.
std::string experiment_label(const DiagramTemplate& diagram, const Overrides& overrides) {
  std::string set = join(overrides, ", ", [](const auto& o) { return o.first + "=" + o.second; });
  return diagram.name() + (set.empty() ? "" : "(" + set + ")");
}

}  // namespace

std::shared_ptr<const DiagramTemplate> Simulation::load_template(const std::string& what) const {
  if (xml_)
    throw InputError(path_ + ": " + what + " needs a diagram file; this simulation was made from a string");
  LoadOptions base;
  base.overrides = overrides_;
  return DiagramTemplate::load(path_, base);
}

std::vector<ParameterRecord> Simulation::parameters() const {
  if (!xml_) return load_template("parameters")->parameter_table();
  LoadOptions load;
  load.overrides = overrides_;
  return load_diagram_text(*xml_, path_, load).parameters;  // the diagram's own only
}

SweepTable Simulation::sweep(SweepSpec spec) const {
  auto diagram = load_template("a sweep");
  spec.simulation = options_;
  spec.simulation.progress = false;
  check_sweep(spec, *diagram);
  SweepTable table;
  table.columns = sweep_columns(spec);
  table.threads = std::min<int>(resolve_jobs(spec.jobs), static_cast<int>(std::max<size_t>(1, plan_sweep(spec).size())));
  auto started = std::chrono::steady_clock::now();
  table.rows = run_sweep(*diagram, spec);
  table.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  table.spec = std::move(spec);
  return table;
}

namespace {

Experiment make_experiment(const TuneExperiment& given, const TuneRequest& request,
                           const std::shared_ptr<const DiagramTemplate>& diagram, const SimulationOverrides& options) {
  Experiment x;
  x.diagram = diagram;
  x.label = experiment_label(*diagram, given.overrides);
  x.overrides = given.overrides;
  x.simulation = options;
  x.simulation.progress = false;
  if (given.t_end) x.simulation.t_end = given.t_end;
  x.objective = request.columns;
  x.objective.kind = parse_objective_kind(given.objective.value_or(request.objective));
  if (given.error) x.objective.error = *given.error;
  x.weight = given.weight.value_or(1.0);
  for (const auto& [name, value] : x.overrides) require_parameter(*diagram, name, "tune experiment");
  for (const auto& v : request.vary) require_parameter(*diagram, v.name, "tune vary");
  for (const auto& column : objective_columns(x.objective))
    require_column(*diagram, column, std::string("objective ") + to_string(x.objective.kind));
  return x;
}

}  // namespace

TuneOutcome Simulation::tune(const TuneRequest& request) const {
  if (request.vary.empty()) throw InputError("tune: give at least one parameter to vary");
  auto main_diagram = load_template("tuning");
  std::map<std::string, std::shared_ptr<const DiagramTemplate>> others;
  std::vector<TuneExperiment> given = request.experiments;
  if (given.empty()) given.emplace_back();
  std::vector<Experiment> experiments;
  TuneOutcome out;
  for (const auto& g : given) {
    auto diagram = main_diagram;
    if (g.diagram) {
      auto& t = others[*g.diagram];
      if (!t) t = Simulation::from_file(*g.diagram).load_template("tuning");
      diagram = t;
    }
    experiments.push_back(make_experiment(g, request, diagram, options_));
    out.labels.push_back(experiments.back().label);
  }
  std::vector<TunedParameter> params;
  for (const auto& v : request.vary) {
    for (const auto& name : out.names)
      if (name == v.name) throw InputError("tune: " + v.name + " is varied twice");
    out.names.push_back(v.name);
    double start = v.start ? *v.start
                           : std::clamp(main_diagram->parameter_value(v.name, experiments.front().overrides),
                                        v.lower, v.upper);
    params.push_back({v.name, v.lower, v.upper, start});
  }
  ExperimentObjective objective(std::move(experiments), out.names, request.combine, request.jobs);
  ScoreLog scores(objective);
  out.result = minimize(params, [&](const std::vector<double>& x) { return scores.evaluate(x); }, request.tuner);
  out.start = scores.start();
  out.best = scores.best();
  return out;
}

}  // namespace blocksim::embed
