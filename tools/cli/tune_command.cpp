// blocksim tune DIAGRAM.xml --vary NAME=LO:HI[:START]... --objective KIND
//   [--experiment "ML=5; ..."]... [--combine sum|max] [--local A] [--global A]
//   [--max-evals N] [--out PARAMS.xml]
// Minimises an objective over logged error signals across experiments (each a set
// of overrides, optionally on another diagram with its own objective and weight),
// the experiments of one evaluation in parallel (over the ranks too under mpirun or
// srun, with the points of a batch: docs/cluster.md). Writes the best values as a
// parameter file for `run --params` and `sweep --params`.
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "framework/cluster/batched_minimize.h"
#include "framework/cluster/cluster_objective.h"
#include "framework/error.h"
#include "framework/studies/objective.h"
#include "framework/io/output_files.h"
#include "framework/io/parameter_file.h"
#include "framework/studies/tuner.h"
#include "tools/cli/commands.h"
#include "tools/cli/exit_codes.h"
#include "tools/cli/interrupts.h"
#include "tools/cli/progress_line.h"
#include "tools/cli/run_support.h"
#include "tools/cli/study_options.h"
#include "tools/cli/tuning_options.h"
#include "framework/text.h"

namespace blocksim::cli {

namespace {

struct TuneArgs : StudyArgs {
  std::string objective, error = "e", signal = "x", ref = "x_ref";
  double max_overshoot = 10, max_settling = 2, max_ess = 1e-3;
  std::string combine = "sum", local = "bobyqa", global = "none";
  int max_evals = 150;
  double xtol = 1e-4;
};

// tune's progress: the tuner's step with the score's first failure.
ProgressStep progress_step(const TunerProgress& p, const Score& score) {
  ProgressStep step{p.evaluation, p.max_evals, p.stage, p.x, p.feasible, p.value, "", p.best_feasible,
                    p.best_value, p.best_x};
  for (const auto& e : score.experiments)
    if (!e.ok) {
      step.failure = e.error;
      break;
    }
  return step;
}

Combine parse_combine(const std::string& text) {
  if (text == "sum") return Combine::Sum;
  if (text == "max") return Combine::Max;
  throw InputError("--combine must be 'sum' or 'max', got '" + text + "'");
}

// InputError unless the experiment's diagram logs every column its objective reads.
void require_objective_columns(const Experiment& x) {
  const auto& logged = x.diagram->log_columns();
  for (const auto& column : objective_columns(x.objective))
    if (std::find(logged.begin(), logged.end(), column) == logged.end())
      throw InputError("--objective " + std::string(to_string(x.objective.kind)) + " needs a logged column '" +
                       column + "' in " + x.diagram->file() + " (columns: " + join(logged) +
                       "; choose one with --error, or --signal/--ref for step-spec)");
}

// One --experiment text ("" for the diagram as it is) as an experiment of the objective.
Experiment make_experiment(const std::string& text, const TuneArgs& a, const SimulationOverrides& sim,
                           const std::vector<VarySpec>& vary, TemplateCache& diagrams) {
  ExperimentSpec spec = text.empty() ? ExperimentSpec{} : parse_experiment(text);
  Experiment x;
  x.diagram = diagrams.get(spec.diagram ? *spec.diagram : a.input.diagram);
  // "tracking_pid(ML=2.5, f=0.5)": which diagram and which overrides; the objective
  // and weight are printed beside it.
  std::string set = join(spec.overrides, ", ", [](const auto& o) { return o.first + "=" + o.second; });
  x.label = x.diagram->name() + (set.empty() ? "" : "(" + set + ")");
  x.overrides = spec.overrides;
  x.simulation = sim;
  if (spec.t_end) x.simulation.t_end = spec.t_end;
  x.objective.kind = spec.objective ? for_option("--experiment '" + text + "' objective",
                                                 [&] { return parse_objective_kind(*spec.objective); })
                                    : for_option("--objective", [&] { return parse_objective_kind(a.objective); });
  x.objective.error = spec.error ? *spec.error : a.error;
  x.objective.signal = a.signal;
  x.objective.reference = a.ref;
  x.objective.limits = {a.max_overshoot, a.max_settling, a.max_ess};
  x.weight = spec.weight ? *spec.weight : 1.0;
  for (const auto& [name, value] : x.overrides) require_parameter(*x.diagram, name, "--experiment", text);
  for (size_t i = 0; i < vary.size(); ++i) require_parameter(*x.diagram, vary[i].name, "--vary", a.vary[i]);
  require_objective_columns(x);
  return x;
}

// What the command line asks to tune: the experiments and the parameters with their
// bounds and starts.
struct TuneProblem {
  std::shared_ptr<const DiagramTemplate> main_diagram;
  std::vector<Experiment> experiments;
  std::vector<std::string> names;
  std::vector<TunedParameter> params;
  Combine combine = Combine::Sum;
};

TuneProblem tune_problem(const TuneArgs& a) {
  TuneProblem p;
  std::vector<VarySpec> vary = parse_varies(a.vary);
  for_option("--objective", [&] { parse_objective_kind(a.objective); });
  p.combine = parse_combine(a.combine);
  TemplateCache diagrams(a.input.load_options());
  p.main_diagram = diagrams.get(a.input.diagram);

  const SimulationOverrides sim = a.run_overrides();
  std::vector<std::string> experiment_texts = a.experiments;
  if (experiment_texts.empty()) experiment_texts.push_back("");
  for (const auto& text : experiment_texts) p.experiments.push_back(make_experiment(text, a, sim, vary, diagrams));

  for (const auto& v : vary) {
    double start = v.start ? *v.start
                           : std::clamp(p.main_diagram->parameter_value(v.name, p.experiments.front().overrides),
                                        v.lower, v.upper);
    p.names.push_back(v.name);
    p.params.push_back({v.name, v.lower, v.upper, start});
  }
  return p;
}

// The score of every point evaluated, batch by batch (over the ranks of an MPI job),
// so the report can show the start's and the best point's experiments. Batches hold
// speculative points off the tuner's path (cluster/batched_minimize.h), so the start
// and the best are looked up from the tuner's result, not tracked call by call.
class ScoreLog {
 public:
  explicit ScoreLog(cluster::ClusterObjective& objective) : objective_(objective) {}
  std::vector<std::pair<double, bool>> evaluate(const std::vector<std::vector<double>>& points) {
    std::vector<Score> batch = objective_.evaluate(points);
    std::vector<std::pair<double, bool>> values;
    for (size_t k = 0; k < points.size(); ++k) {
      values.emplace_back(batch[k].total, batch[k].feasible);
      scores_[points[k]] = std::move(batch[k]);
    }
    return values;
  }
  // A point evaluated (an empty score for one that was not).
  const Score& at(const std::vector<double>& x) const {
    static const Score none;
    auto it = scores_.find(x);
    return it == scores_.end() ? none : it->second;
  }
  void keep_result(const TuneResult& r) {
    start_ = at(r.start);
    best_ = at(r.best);
  }
  const Score& start() const { return start_; }
  const Score& best() const { return best_; }

 private:
  cluster::ClusterObjective& objective_;
  std::map<std::vector<double>, Score> scores_;
  Score start_, best_;
};

TunerOptions tuner_options(const TuneArgs& a) {
  TunerOptions o;
  o.local = a.local;
  o.global = a.global == "none" ? "" : a.global;
  o.max_evals = a.max_evals;
  o.global_evals = a.global_evals;
  o.xtol = a.xtol;
  o.seed = a.seed;
  return o;
}

// "1*itae of loop + 0.5*rmse of loop(ML=5)", or "max(...)".
std::string objective_description(const TuneProblem& p) {
  std::string description = join(p.experiments, p.combine == Combine::Sum ? " + " : ", ", [](const Experiment& x) {
    return g(x.weight) + "*" + to_string(x.objective.kind) + " of " + x.label;
  });
  return p.combine == Combine::Max ? "max(" + description + ")" : description;
}

void print_tune_report(std::ostream& out, const TuneArgs& a, const TuneProblem& p, const TunerOptions& o,
                       const TuneResult& r, const ScoreLog& scores, double wall) {
  out << "tune: " << p.main_diagram->name() << ", " << p.names.size() << " parameters, " << p.experiments.size()
      << " experiment" << (p.experiments.size() == 1 ? "" : "s") << " (" << a.combine << "), "
      << (o.global.empty() ? "" : o.global + " then ") << a.local << ": " << r.evaluations << " evaluations ("
      << r.infeasible << " infeasible) in " << std::fixed << std::setprecision(1) << wall << " s\n"
      << std::defaultfloat;
  out << "  stop: " << r.stop_reason << "\n";
  if (!r.feasible) return;
  out << "  objective: start " << (r.start_feasible ? g(r.start_value) : "infeasible") << " -> best "
      << g(r.best_value);
  if (r.start_feasible && r.start_value != 0)
    out << " (" << std::showpos << std::fixed << std::setprecision(1) << 100 * (r.best_value / r.start_value - 1)
        << " %)" << std::noshowpos << std::defaultfloat;
  out << "\n";
  for (size_t i = 0; i < p.names.size(); ++i) {
    const char* bound = bound_reached(p.params[i], r.best[i]);
    out << "  " << p.names[i] << " = " << g(r.start[i]) << " -> " << g(r.best[i]) << "   [" << g(p.params[i].lower)
        << ", " << g(p.params[i].upper) << "]" << (bound ? std::string("   <- on its ") + bound + " bound" : "")
        << "\n";
  }
  out << "  per experiment (objective, weight): start -> best\n";
  for (size_t i = 0; i < p.experiments.size(); ++i) {
    const auto& s0 = scores.start().experiments[i];
    const auto& s1 = scores.best().experiments[i];
    out << "    " << p.experiments[i].label << " (" << to_string(p.experiments[i].objective.kind) << ", "
        << g(p.experiments[i].weight) << "): " << (s0.ok ? g(s0.value) : "failed") << " -> "
        << (s1.ok ? g(s1.value) : "failed") << "\n";
  }
}

// A warning per parameter that finished on a bound (bound_reached): printed even
// with --quiet, since the range, not the tuner, may have decided the answer.
void warn_of_bounds(std::ostream& out, const TuneProblem& p, const TuneResult& r) {
  for (size_t i = 0; i < p.names.size(); ++i)
    if (const char* bound = bound_reached(p.params[i], r.best[i]))
      out << "warning: " << p.names[i] << " = " << g(r.best[i]) << " finished on its " << bound << " bound ("
          << "range [" << g(p.params[i].lower) << ", " << g(p.params[i].upper)
          << "]): the best value may lie outside it; widen the range with --vary\n";
}

void write_tuned_parameters(std::ostream& out, const TuneProblem& p, const TunerOptions& o,
                            const std::string& local, const TuneResult& r) {
  ParameterFile pf;
  pf.diagram = p.main_diagram->name();
  pf.doc = "tuned by blocksim tune";
  std::map<std::string, std::string> units;
  DiagramInstance inst = p.main_diagram->instantiate(p.experiments.front().overrides);
  for (const auto& param : inst.parameters) units[param.name] = param.unit;
  for (size_t i = 0; i < p.names.size(); ++i)
    pf.entries.push_back({p.names[i], format_number(r.best[i]), units.count(p.names[i]) ? units[p.names[i]] : "",
                          "tuned in [" + format_number(p.params[i].lower) + ", " + format_number(p.params[i].upper) +
                              "] from " + format_number(r.start[i]),
                          0});
  pf.tuning = {{"objective", objective_description(p)},
               {"value", format_number(r.best_value)},
               {"start_value", r.start_feasible ? format_number(r.start_value) : "infeasible"},
               {"evaluations", std::to_string(r.evaluations)},
               {"infeasible", std::to_string(r.infeasible)},
               {"algorithm", (o.global.empty() ? "" : o.global + "+") + local},
               {"stop", r.stop_reason}};
  write_parameter_file(out, pf);
}

void write_tune_json(std::ostream& out, const TuneProblem& p, const TuneResult& r, const ScoreLog& scores,
                     double wall) {
  nlohmann::json j;
  j["diagram"] = p.main_diagram->name();
  j["objective"] = objective_description(p);
  j["evaluations"] = r.evaluations;
  j["infeasible"] = r.infeasible;
  j["stop"] = r.stop_reason;
  j["status"] = r.interrupted ? "interrupted" : "ok";
  j["wall_s"] = wall;
  j["start_value"] = r.start_feasible ? nlohmann::json(r.start_value) : nlohmann::json(nullptr);
  j["best_value"] = r.best_value;
  for (size_t i = 0; i < p.names.size(); ++i) {
    const char* bound = bound_reached(p.params[i], r.best[i]);
    j["parameters"][p.names[i]] = {{"start", r.start[i]},
                                   {"best", r.best[i]},
                                   {"lower", p.params[i].lower},
                                   {"upper", p.params[i].upper},
                                   {"at_bound", bound ? nlohmann::json(bound) : nlohmann::json(nullptr)}};
  }
  for (size_t i = 0; i < p.experiments.size(); ++i) {
    const ExperimentScore& start = scores.start().experiments[i];
    j["experiments"].push_back({{"label", p.experiments[i].label},
                                {"objective", to_string(p.experiments[i].objective.kind)},
                                {"weight", p.experiments[i].weight},
                                {"start", start.ok ? nlohmann::json(start.value) : nlohmann::json(nullptr)},
                                {"best", scores.best().experiments[i].value}});
  }
  out << j.dump(2) << "\n";
}

int tune(const TuneArgs& a) {
  InterruptHandlers handlers;  // SIGINT/SIGTERM end the search with the best point so far
  using Clock = std::chrono::steady_clock;
  auto started = Clock::now();
  const TuneProblem p = tune_problem(a);
  ExperimentObjective objective(p.experiments, p.names, p.combine, a.jobs);
  cluster::Session session;  // MPI when mpirun or srun started us
  cluster::ClusterObjective spread(session, objective, a.jobs);
  if (!session.is_root()) {
    spread.serve();
    return 0;
  }
  // The outputs are checked (and their temporary files made) before the tuning, and
  // committed together after it, by rank 0 only (framework/io/output_files.h).
  std::unique_ptr<StudyOutputs> outputs;
  try {
    outputs = std::make_unique<StudyOutputs>(a);
  } catch (...) {
    spread.finish();  // the other ranks wait in serve(): let them go
    throw;
  }
  ProgressLine progress("tune", "J", p.names, a.quiet);
  ScoreLog scores(spread);
  TunerOptions o = tuner_options(a);
  o.progress = [&](const TunerProgress& step) { progress.update(progress_step(step, scores.at(step.x))); };
  TuneResult r;
  try {
    r = cluster::minimize_in_batches(
        p.params, [&](const std::vector<std::vector<double>>& points) { return scores.evaluate(points); }, o,
        spread.batch_points());
  } catch (...) {
    spread.finish();  // the other ranks wait between rounds: let them go
    throw;
  }
  spread.finish();
  progress.finish();
  if (r.interrupted && r.evaluations == 0) {
    std::cerr << "blocksim: tune interrupted (" << signal_name(r.interrupted)
              << ") before its first evaluation finished: nothing written\n";
    return interrupted_exit_code(r.interrupted);
  }
  scores.keep_result(r);
  double wall = std::chrono::duration<double>(Clock::now() - started).count();

  if (!a.quiet) print_tune_report(std::cout, a, p, o, r, scores, wall);
  if (!r.feasible) {
    std::string first;
    for (const auto& e : scores.start().experiments)
      if (!e.ok) {
        first = e.error;
        break;
      }
    std::cerr << "error: no feasible point found: every simulation failed (first: " << first << ")\n";
    return kExitSolverFailure;
  }
  if (!a.out.empty()) {
    write_tuned_parameters(outputs->parameters->stream(), p, o, a.local, r);
    if (!a.quiet) std::cout << "  parameters -> " << a.out << "\n";
  }
  warn_of_bounds(std::cerr, p, r);
  if (outputs->json) write_tune_json(outputs->json->stream(), p, r, scores, wall);
  outputs->files.commit();
  if (r.interrupted) {
    std::cerr << "blocksim: tune interrupted (" << signal_name(r.interrupted) << ") after " << r.evaluations
              << " evaluations: the best of them is kept\n";
    return interrupted_exit_code(r.interrupted);
  }
  return 0;
}

}  // namespace

Action add_tune_command(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* sub = app.add_subcommand("tune", "optimise diagram parameters (controller gains) against an objective");
  const StudyHelp help{"a parameter to tune: NAME=LO:HI[:START] (repeatable; START: the diagram's value)",
                       "one experiment: \"NAME=VALUE; ...\" overrides, optionally with diagram:FILE objective:KIND "
                       "weight:W t-end:T error:COLUMN (repeatable; default: the diagram as it is)",
                       "of the budget, for the global stage (default half)",
                       "experiments run in parallel (default: one per core)",
                       "write the best values as a parameter file (for run/sweep --params)",
                       "print nothing on success (no progress, no report; warnings still on stderr)"};
  add_study_inputs(*sub, *a, help);
  sub->add_option("--objective", a->objective, "ise | iae | itae | rmse (of --error) | step-spec (of --signal vs --ref)")
      ->required();
  sub->add_option("--combine", a->combine, "sum (weighted sum, default) | max (worst weighted experiment)");
  sub->add_option("--error", a->error, "logged error column for ise/iae/itae/rmse (default e)");
  sub->add_option("--signal", a->signal, "step-spec: logged response column (default x)");
  sub->add_option("--ref", a->ref, "step-spec: logged set-point column (default x_ref)");
  sub->add_option("--max-overshoot", a->max_overshoot, "step-spec: overshoot limit [%] (default 10)")->check(finite_positive());
  sub->add_option("--max-settling", a->max_settling, "step-spec: 2 % settling time limit [s] (default 2)")->check(finite_positive());
  sub->add_option("--max-ess", a->max_ess, "step-spec: steady-state error limit (default 1e-3)")->check(finite_positive());
  sub->add_option("--local", a->local, "local method: bobyqa (default) | sbplx | neldermead | cobyla")
      ->check(CLI::IsMember(local_algorithms()));
  sub->add_option("--global", a->global, "global first stage: none (default) | direct | crs2")
      ->check(CLI::IsMember({"none", "direct", "crs2"}));
  sub->add_option("--max-evals", a->max_evals, "evaluation budget, the start's included (default 150)")
      ->check(CLI::Range(2, 1000000));
  sub->add_option("--xtol", a->xtol, "stop when steps are below this fraction of each range (default 1e-4)")
      ->check(finite_positive());
  add_study_search(*sub, *a, help);
  add_study_outputs(*sub, *a, help);
  return [a]() { return tune(*a); };
}

}  // namespace blocksim::cli
