// blocksim fit DIAGRAM.xml --vary NAME=LO:HI[:START]... (--data FILE --match SIGNAL=COLUMN[:NOISE]...
//   | --target "KEY=VALUE[:SCALE], ...") [--experiment "ML=5; data:FILE; match:...; target:..."]...
//   [--global auto|none|direct|crs2] [--out PARAMS.xml] [--json FILE] [--plot DIR]
// Estimates diagram parameters and initial states by weighted least squares over
// experiments (framework/studies/fit.h; docs/fitting.md): prints the estimates with
// their standard errors, the correlation matrix and the parameters the data cannot
// identify; writes them as a parameter file for `run --params`.
#include <chrono>
#include <iostream>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/io/output_files.h"
#include "framework/studies/fit.h"
#include "tools/cli/commands.h"
#include "tools/cli/exit_codes.h"
#include "tools/cli/fit_options.h"
#include "tools/cli/fit_report.h"
#include "tools/cli/interrupts.h"
#include "tools/cli/progress_line.h"
#include "tools/cli/run_support.h"
#include "tools/cli/study_options.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {

struct FitArgs : StudyArgs {
  std::vector<std::string> matches, targets;
  std::string data, time_column = "time", signal = "x", ref = "x_ref";
  std::string global = "auto";
  int local_evals = 0, max_iterations = 30;
  double step = 1e-3, failure_residual = 1e3;
  std::string plot;
};

// The data files of the experiments, each read once.
class DataCache {
 public:
  std::shared_ptr<const MeasuredData> get(const std::string& path, const std::string& time_column) {
    auto& d = data_[path];
    if (!d) d = std::make_shared<const MeasuredData>(MeasuredData::read(path, time_column));
    return d;
  }

 private:
  std::map<std::string, std::shared_ptr<const MeasuredData>> data_;
};

// The experiment's own data:, match:, target:, signal:, ref: items over the
// command line's --data, --match, --target, --signal, --ref.
void apply_fit_items(FitExperiment& x, const ExperimentSpec& spec, const FitArgs& a, DataCache& data) {
  std::optional<std::string> data_file = a.data.empty() ? std::nullopt : std::optional<std::string>(a.data);
  std::vector<SignalMatch> own_matches;
  std::vector<MetricTarget> own_targets;
  const std::string option = "--experiment '" + spec.text + "'";
  for (const auto& [key, value] : spec.extras) {
    if (key == "data") data_file = value;
    else if (key == "match") own_matches.push_back(parse_match(value, option + " match"));
    else if (key == "target") {
      for (auto& t : parse_targets(value, option + " target")) own_targets.push_back(t);
    } else if (key == "signal") x.signal = value;
    else if (key == "ref") x.reference = value;
  }
  if (data_file) x.data = data.get(*data_file, a.time_column);
  if (!own_matches.empty()) x.matches = own_matches;
  else
    for (const auto& m : a.matches) x.matches.push_back(parse_match(m));
  if (!own_targets.empty()) x.targets = own_targets;
  else
    for (const auto& t : a.targets)
      for (auto& target : parse_targets(t)) x.targets.push_back(target);
  if (x.data && x.matches.empty())
    throw InputError(option + ": data without --match: say which logged signal each data column is");
}

FitExperiment make_fit_experiment(const std::string& text, const FitArgs& a, const SimulationOverrides& sim,
                                  TemplateCache& diagrams, DataCache& data) {
  ExperimentSpec spec =
      text.empty() ? ExperimentSpec{} : parse_experiment(text, {"data", "match", "target", "signal", "ref"});
  if (spec.objective || spec.error)
    throw InputError("--experiment '" + text + "': objective: and error: are tune's; fit takes data:, match:, target:");
  FitExperiment x;
  x.diagram = diagrams.get(spec.diagram ? *spec.diagram : a.input.diagram);
  std::string set = join(spec.overrides, ", ", [](const auto& o) { return o.first + "=" + o.second; });
  x.label = x.diagram->name() + (set.empty() ? "" : "(" + set + ")");
  x.overrides = spec.overrides;
  x.simulation = sim;
  if (spec.t_end) x.simulation.t_end = spec.t_end;
  x.weight = spec.weight ? *spec.weight : 1.0;
  x.signal = a.signal;
  x.reference = a.ref;
  for (const auto& [name, value] : x.overrides) require_parameter(*x.diagram, name, "--experiment", text);
  apply_fit_items(x, spec, a, data);
  return x;
}

// The start of a --vary without START: the diagram's value (clamped into the
// bounds), or the middle of the range for an initial state.
double default_start(const VarySpec& v, const FitExperiment& first) {
  if (v.name.rfind(kInitialStatePrefix, 0) == 0) return 0.5 * (v.lower + v.upper);
  return std::clamp(first.diagram->parameter_value(v.name, first.overrides), v.lower, v.upper);
}

FitProblem fit_problem(const FitArgs& a) {
  FitProblem p;
  std::vector<VarySpec> vary = parse_varies(a.vary);
  TemplateCache diagrams(a.input.load_options());
  DataCache data;
  p.main_diagram = diagrams.get(a.input.diagram);
  const SimulationOverrides sim = a.run_overrides();
  std::vector<std::string> texts = a.experiments;
  if (texts.empty()) texts.push_back("");
  for (const auto& text : texts) p.experiments.push_back(make_fit_experiment(text, a, sim, diagrams, data));
  for (const auto& v : vary) {
    if (v.name.rfind(kInitialStatePrefix, 0) != 0)
      for (const auto& x : p.experiments) require_parameter(*x.diagram, v.name, "--vary", v.name);
    p.params.push_back({v.name, v.lower, v.upper, v.start ? *v.start : default_start(v, p.experiments.front())});
  }
  for (const auto& x : p.experiments) {
    std::vector<std::string> names;
    for (const auto& q : p.params) names.push_back(q.name);
    for_option("--experiment '" + x.label + "'", [&] { check_fit_experiment(x, names); });
  }
  return p;
}

FitOptions fit_options(const FitArgs& a, const FitProblem& p) {
  FitOptions o;
  bool any_target = std::any_of(p.experiments.begin(), p.experiments.end(),
                                [](const FitExperiment& x) { return !x.targets.empty(); });
  o.global = a.global == "auto" ? (any_target ? "direct" : "") : (a.global == "none" ? "" : a.global);
  o.global_evals = a.global_evals;
  o.local_evals = a.local_evals;
  o.max_iterations = a.max_iterations;
  o.step_fraction = a.step;
  o.failure_residual = a.failure_residual;
  o.seed = a.seed;
  o.jobs = a.jobs;
  return o;
}

int fit_command(const FitArgs& a) {
  InterruptHandlers handlers;  // SIGINT/SIGTERM end the fit at the next evaluation with the best point so far
  auto started = std::chrono::steady_clock::now();
  const FitProblem p = fit_problem(a);
  FitOptions o = fit_options(a, p);
  // Outputs are checked before the fit and committed together after it.
  StudyOutputs outputs(a);
  std::vector<std::string> names;
  for (const auto& q : p.params) names.push_back(q.name);
  ProgressLine progress("fit", "S", names, a.quiet);
  o.progress = [&](const FitProgress& s) {
    progress.update({s.evaluation, s.budget, s.stage, s.x, s.ok, s.cost, s.error, true, s.best_cost, s.best_x});
  };
  FitResult r;
  try {
    r = fit(p.experiments, p.params, o);
  } catch (const Interrupted& e) {
    progress.finish();
    std::cerr << "blocksim: fit interrupted (" << signal_name(e.signal())
              << ") before the start was evaluated: nothing written\n";
    return interrupted_exit_code(e.signal());
  }
  progress.finish();
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  print_fit_report(std::cout, p, o, r, wall);
  if (!r.ok && !r.interrupted) {
    std::string first;
    for (const auto& e : r.experiments)
      if (!e.ok) first = first.empty() ? e.error : first;
    std::cerr << "error: the fit ends at a point where a simulation fails (" << first << ")\n";
    return kExitSolverFailure;
  }
  if (outputs.parameters) {
    write_fit_parameters(outputs.parameters->stream(), p, o, r);
    std::cout << "  parameters -> " << a.out << "\n";
  }
  if (outputs.json) write_fit_json(outputs.json->stream(), p, o, r, wall);
  if (!a.plot.empty() && !r.interrupted) {  // the plots' runs would be interrupted too
    for (const auto& png : write_fit_plots(a.plot, p, r, outputs.files)) std::cout << "  plot -> " << png << "\n";
  }
  outputs.files.commit();
  if (r.interrupted) {
    std::cerr << "blocksim: fit interrupted (" << signal_name(r.interrupted) << ") after " << r.evaluations
              << " runs: the best point so far is the estimate" << (a.out.empty() ? "" : " in " + a.out)
              << " (no standard errors" << (a.plot.empty() ? "" : ", no plots") << ")\n";
    return interrupted_exit_code(r.interrupted);
  }
  return 0;
}

}  // namespace

Action add_fit_command(CLI::App& app) {
  auto a = std::make_shared<FitArgs>();
  CLI::App* sub = app.add_subcommand("fit", "estimate diagram parameters from measured data or metric targets");
  const StudyHelp help{
      "a parameter to estimate: NAME=LO:HI[:START] or initial:BLOCK.STATE=LO:HI[:START] (repeatable)",
      "one experiment: \"NAME=VALUE; ...\" overrides with diagram:FILE data:FILE match:SIGNAL=COLUMN "
      "target:KEY=VALUE[:SCALE] signal:COL ref:COL weight:W t-end:T (repeatable; default: the diagram)",
      "runs of the global stage (default 30 per parameter)",
      "runs in parallel (default: one per core)",
      "write the estimates as a parameter file (for run/sweep --params)",
      "no progress output"};
  add_study_inputs(*sub, *a, help);
  sub->add_option("--data", a->data, "measured data: CSV with a time column (docs/fitting.md)")
      ->check(CLI::ExistingFile);
  sub->add_option("--time-column", a->time_column, "the data's time column (default time)");
  sub->add_option("--match", a->matches,
                  "a logged signal against a data column: SIGNAL=COLUMN[:NOISE] or SIGNAL=COLUMN:weight=W (repeatable)");
  sub->add_option("--target", a->targets,
                  "metric targets: \"KEY=VALUE[:SCALE], ...\" (rise_time_s, overshoot_percent, ...; repeatable)");
  sub->add_option("--signal", a->signal, "the logged response the metrics are of (default x)");
  sub->add_option("--ref", a->ref, "the logged set point of the step and tracking metrics (default x_ref)");
  sub->add_option("--global", a->global,
                  "global first stage: auto (direct with metric targets, default) | none | direct | crs2")
      ->check(CLI::IsMember({"auto", "none", "direct", "crs2"}));
  sub->add_option("--local-evals", a->local_evals,
                  "BOBYQA runs after the global stage, before Levenberg-Marquardt (default 0)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-iterations", a->max_iterations, "Levenberg-Marquardt iterations (default 30)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--step", a->step, "central-difference step, a fraction of each value (default 1e-3)")
      ->check(finite_positive());
  sub->add_option("--failure-residual", a->failure_residual,
                  "every residual of a failed run (default 1e3)")->check(finite_positive());
  add_study_search(*sub, *a, help);
  add_study_outputs(*sub, *a, help);
  sub->add_option("--plot", a->plot, "write data against the fitted model, per experiment and signal, to this folder");
  return [a]() { return fit_command(*a); };
}

}  // namespace blocksim::cli
