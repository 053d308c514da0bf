// blocksim tune DIAGRAM.xml --vary NAME=LO:HI[:START]... --objective KIND
//   [--experiment "ML=5; ..."]... [--combine sum|max] [--local A] [--global A]
//   [--max-evals N] [--out PARAMS.xml]
// Minimises an objective over logged error signals across experiments (each a set
// of overrides, optionally on another diagram with its own objective and weight),
// the experiments of one evaluation in parallel. Writes the best values as a
// parameter file for `run --params` and `sweep --params`.
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "framework/error.h"
#include "framework/studies/objective.h"
#include "framework/io/output_files.h"
#include "framework/io/parameter_file.h"
#include "framework/studies/tuner.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_support.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {

struct TuneArgs {
  std::string diagram;
  std::vector<std::string> vary, experiments, params, sets;
  std::string objective, error = "e", signal = "x", ref = "x_ref";
  double max_overshoot = 10, max_settling = 2, max_ess = 1e-3;
  std::string combine = "sum", local = "bobyqa", global = "none";
  int max_evals = 150, global_evals = 0, jobs = 0;
  double xtol = 1e-4;
  unsigned long seed = 1;
  SimulationOverrides sim;
  std::string output_times;
  std::string out, json;
  bool quiet = false;
};

std::string g(double v, int digits = 6) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string point_text(const std::vector<std::string>& names, const std::vector<double>& x) {
  std::string s;
  for (size_t i = 0; i < names.size() && i < x.size(); ++i) s += (i ? " " : "") + names[i] + "=" + g(x[i], 5);
  return s;
}

// Progress on stderr: a bar redrawn in place on a terminal, one line per evaluation otherwise.
class TuneProgress {
 public:
  TuneProgress(std::vector<std::string> names, bool quiet)
      : names_(std::move(names)), terminal_(stderr_is_terminal()), quiet_(quiet) {}
  ~TuneProgress() { finish(); }

  void update(const TunerProgress& p, const Score& score) {
    if (quiet_) return;
    std::string best = p.best_feasible ? g(p.best_value, 5) : "none feasible";
    if (!terminal_) {
      std::string value = p.feasible ? g(p.value, 6) : "infeasible (" + first_error(score) + ")";
      std::fprintf(stderr, "tune: eval %d/%d [%s] J = %s, best %s, %s\n", p.evaluation, p.max_evals,
                   p.stage.c_str(), value.c_str(), best.c_str(), point_text(names_, p.x).c_str());
      return;
    }
    const int width = 24;
    int filled = p.max_evals > 0 ? width * p.evaluation / p.max_evals : 0;
    std::string bar = "[" + std::string(static_cast<size_t>(std::min(filled, width)), '#') +
                      std::string(static_cast<size_t>(width - std::min(filled, width)), '.') + "]";
    std::string line = bar + " " + std::to_string(p.evaluation) + "/" + std::to_string(p.max_evals) + " " +
                       p.stage + "  best " + best + "  " + point_text(names_, p.best_x);
    size_t cols = static_cast<size_t>(terminal_columns() - 1);
    if (line.size() > cols) line.resize(cols);
    std::fprintf(stderr, "\r%-*s", static_cast<int>(cols), line.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  static std::string first_error(const Score& s) {
    for (const auto& e : s.experiments)
      if (!e.ok) return e.error.size() > 120 ? e.error.substr(0, 117) + "..." : e.error;
    return "?";
  }
  std::vector<std::string> names_;
  bool terminal_, quiet_, shown_ = false;
};

int tune(const TuneArgs& a) {
  using Clock = std::chrono::steady_clock;
  auto started = Clock::now();
  if (a.vary.empty()) throw InputError("--vary: give at least one parameter to tune, as NAME=LO:HI[:START]");
  std::vector<VarySpec> vary;
  for (const auto& v : a.vary) {
    vary.push_back(parse_vary(v));
    for (size_t i = 0; i + 1 < vary.size(); ++i)
      if (vary[i].name == vary.back().name) throw InputError("--vary '" + v + "': " + vary.back().name + " is varied twice");
  }
  ObjectiveKind default_kind = parse_objective_kind(a.objective, "--objective");
  Combine combine;
  if (a.combine == "sum") combine = Combine::Sum;
  else if (a.combine == "max") combine = Combine::Max;
  else throw InputError("--combine must be 'sum' or 'max', got '" + a.combine + "'");
  // The outputs are checked (and their temporary files made) before the tuning, and
  // committed together after it (framework/io/output_files.h).
  OutputSet outputs;
  AtomicFile* parameters_file = a.out.empty() ? nullptr : &outputs.add(a.out);
  AtomicFile* json_file = a.json.empty() ? nullptr : &outputs.add(a.json);

  LoadOptions base;
  base.overrides = collect_overrides(a.params, a.sets);
  std::map<std::string, std::shared_ptr<const DiagramTemplate>> templates;
  auto diagram = [&](const std::string& path) {
    auto& t = templates[path];
    if (!t) t = DiagramTemplate::load(path, base);
    return t;
  };
  auto main_diagram = diagram(a.diagram);

  SimulationOverrides sim = a.sim;
  if (!a.output_times.empty()) sim.output_times = parse_number_list(a.output_times, "--output-times");
  sim.progress = false;

  std::vector<std::string> experiment_texts = a.experiments;
  if (experiment_texts.empty()) experiment_texts.push_back("");
  std::vector<Experiment> experiments;
  for (const auto& text : experiment_texts) {
    ExperimentSpec spec = text.empty() ? ExperimentSpec{} : parse_experiment(text);
    Experiment x;
    x.diagram = spec.diagram ? diagram(*spec.diagram) : main_diagram;
    // "tracking_pid(ML=2.5, f=0.5)": which diagram and which overrides; the objective
    // and weight are printed beside it.
    std::string set;
    for (const auto& [name, value] : spec.overrides) set += (set.empty() ? "" : ", ") + name + "=" + value;
    x.label = x.diagram->name() + (set.empty() ? "" : "(" + set + ")");
    x.overrides = spec.overrides;
    x.simulation = sim;
    if (spec.t_end) x.simulation.t_end = spec.t_end;
    x.objective.kind = spec.objective ? parse_objective_kind(*spec.objective, "--experiment '" + text + "' objective")
                                      : default_kind;
    x.objective.error = spec.error ? *spec.error : a.error;
    x.objective.signal = a.signal;
    x.objective.reference = a.ref;
    x.objective.limits = {a.max_overshoot, a.max_settling, a.max_ess};
    x.weight = spec.weight ? *spec.weight : 1.0;
    for (const auto& [name, value] : x.overrides) require_parameter(*x.diagram, name, "--experiment", text);
    for (size_t i = 0; i < vary.size(); ++i) require_parameter(*x.diagram, vary[i].name, "--vary", a.vary[i]);
    for (const auto& column : objective_columns(x.objective)) {
      const auto& logged = x.diagram->log_columns();
      if (std::find(logged.begin(), logged.end(), column) == logged.end()) {
        std::string list;
        for (const auto& c : logged) list += (list.empty() ? "" : ", ") + c;
        throw InputError("--objective " + std::string(to_string(x.objective.kind)) + " needs a logged column '" +
                         column + "' in " + x.diagram->file() + " (columns: " + list +
                         "; choose one with --error, or --signal/--ref for step-spec)");
      }
    }
    experiments.push_back(std::move(x));
  }

  std::vector<std::string> names;
  std::vector<TunedParameter> params;
  for (const auto& v : vary) {
    double start = v.start ? *v.start
                           : std::clamp(main_diagram->parameter_value(v.name, experiments.front().overrides),
                                        v.lower, v.upper);
    names.push_back(v.name);
    params.push_back({v.name, v.lower, v.upper, start});
  }

  ExperimentObjective objective(experiments, names, combine, a.jobs);
  TuneProgress progress(names, a.quiet);
  Score last, start_score, best_score;
  int calls = 0;
  double best_total = 0;
  bool best_feasible = false;
  TunerObjective f = [&](const std::vector<double>& x) {
    last = objective.evaluate(x);
    if (++calls == 1) start_score = best_score = last;
    if (last.feasible && (!best_feasible || last.total < best_total)) {
      best_total = last.total;
      best_feasible = true;
      best_score = last;
    }
    return std::make_pair(last.total, last.feasible);
  };
  TunerOptions o;
  o.local = a.local;
  o.global = a.global == "none" ? "" : a.global;
  o.max_evals = a.max_evals;
  o.global_evals = a.global_evals;
  o.xtol = a.xtol;
  o.seed = a.seed;
  o.progress = [&](const TunerProgress& p) { progress.update(p, last); };
  TuneResult r = minimize(params, f, o);
  progress.finish();
  double wall = std::chrono::duration<double>(Clock::now() - started).count();

  std::ostream& out = std::cout;
  out << "tune: " << main_diagram->name() << ", " << names.size() << " parameters, " << experiments.size()
      << " experiment" << (experiments.size() == 1 ? "" : "s") << " (" << a.combine << "), "
      << (o.global.empty() ? "" : o.global + " then ") << a.local << ": " << r.evaluations << " evaluations ("
      << r.infeasible << " infeasible) in " << std::fixed << std::setprecision(1) << wall << " s\n"
      << std::defaultfloat;
  out << "  stop: " << r.stop_reason << "\n";
  if (!r.feasible) {
    std::cerr << "error: no feasible point found: every simulation failed (first: ";
    for (const auto& e : start_score.experiments)
      if (!e.ok) {
        std::cerr << e.error;
        break;
      }
    std::cerr << ")\n";
    return 3;
  }
  out << "  objective: start " << (r.start_feasible ? g(r.start_value) : "infeasible") << " -> best "
      << g(r.best_value);
  if (r.start_feasible && r.start_value != 0)
    out << " (" << std::showpos << std::fixed << std::setprecision(1) << 100 * (r.best_value / r.start_value - 1)
        << " %)" << std::noshowpos << std::defaultfloat;
  out << "\n";
  for (size_t i = 0; i < names.size(); ++i)
    out << "  " << names[i] << " = " << g(r.start[i]) << " -> " << g(r.best[i]) << "   [" << g(params[i].lower)
        << ", " << g(params[i].upper) << "]\n";
  out << "  per experiment (objective, weight): start -> best\n";
  for (size_t i = 0; i < experiments.size(); ++i) {
    const auto& s0 = start_score.experiments[i];
    const auto& s1 = best_score.experiments[i];
    out << "    " << experiments[i].label << " (" << to_string(experiments[i].objective.kind) << ", "
        << g(experiments[i].weight) << "): " << (s0.ok ? g(s0.value) : "failed") << " -> "
        << (s1.ok ? g(s1.value) : "failed") << "\n";
  }

  std::string description;
  for (size_t i = 0; i < experiments.size(); ++i)
    description += (i ? (combine == Combine::Sum ? " + " : ", ") : "") + g(experiments[i].weight) + "*" +
                   to_string(experiments[i].objective.kind) + " of " + experiments[i].label;
  if (combine == Combine::Max) description = "max(" + description + ")";
  if (!a.out.empty()) {
    ParameterFile pf;
    pf.diagram = main_diagram->name();
    pf.doc = "tuned by blocksim tune";
    std::map<std::string, std::string> units;
    DiagramInstance inst = main_diagram->instantiate(experiments.front().overrides);
    for (const auto& p : inst.parameters) units[p.name] = p.unit;
    for (size_t i = 0; i < names.size(); ++i)
      pf.entries.push_back({names[i], format_number(r.best[i]), units.count(names[i]) ? units[names[i]] : "",
                            "tuned in [" + format_number(params[i].lower) + ", " + format_number(params[i].upper) +
                                "] from " + format_number(r.start[i]),
                            0});
    pf.tuning = {{"objective", description},
                 {"value", format_number(r.best_value)},
                 {"start_value", r.start_feasible ? format_number(r.start_value) : "infeasible"},
                 {"evaluations", std::to_string(r.evaluations)},
                 {"infeasible", std::to_string(r.infeasible)},
                 {"algorithm", (o.global.empty() ? "" : o.global + "+") + a.local},
                 {"stop", r.stop_reason}};
    write_parameter_file(parameters_file->stream(), pf);
    out << "  parameters -> " << a.out << "\n";
  }
  if (!a.json.empty()) {
    nlohmann::json j;
    j["diagram"] = main_diagram->name();
    j["objective"] = description;
    j["evaluations"] = r.evaluations;
    j["infeasible"] = r.infeasible;
    j["stop"] = r.stop_reason;
    j["wall_s"] = wall;
    j["start_value"] = r.start_feasible ? nlohmann::json(r.start_value) : nlohmann::json(nullptr);
    j["best_value"] = r.best_value;
    for (size_t i = 0; i < names.size(); ++i)
      j["parameters"][names[i]] = {{"start", r.start[i]}, {"best", r.best[i]}, {"lower", params[i].lower},
                                   {"upper", params[i].upper}};
    for (size_t i = 0; i < experiments.size(); ++i)
      j["experiments"].push_back({{"label", experiments[i].label},
                                  {"objective", to_string(experiments[i].objective.kind)},
                                  {"weight", experiments[i].weight},
                                  {"start", start_score.experiments[i].ok ? nlohmann::json(start_score.experiments[i].value)
                                                                          : nlohmann::json(nullptr)},
                                  {"best", best_score.experiments[i].value}});
    json_file->stream() << j.dump(2) << "\n";
  }
  outputs.commit();
  return 0;
}

}  // namespace

Action add_tune_command(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* sub = app.add_subcommand("tune", "optimise diagram parameters (controller gains) against an objective");
  sub->add_option("diagram", a->diagram, "diagram XML file")->required()->check(CLI::ExistingFile);
  sub->add_option("--vary", a->vary, "a parameter to tune: NAME=LO:HI[:START] (repeatable; START: the diagram's value)");
  sub->add_option("--objective", a->objective, "ise | iae | itae | rmse (of --error) | step-spec (of --signal vs --ref)")
      ->required();
  sub->add_option("--experiment", a->experiments,
                  "one experiment: \"NAME=VALUE; ...\" overrides, optionally with diagram:FILE objective:KIND "
                  "weight:W t-end:T error:COLUMN (repeatable; default: the diagram as it is)");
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
  sub->add_option("--global-evals", a->global_evals, "of the budget, for the global stage (default half)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--xtol", a->xtol, "stop when steps are below this fraction of each range (default 1e-4)")
      ->check(finite_positive());
  sub->add_option("--seed", a->seed, "seed of the randomised global method (crs2)");
  sub->add_option("--jobs,-j", a->jobs, "experiments run in parallel (default: one per core)")->check(CLI::Range(0, 1024));
  sub->add_option("--params", a->params, "parameter file applied to every experiment before --set (repeatable)")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", a->sets, "override a parameter in every experiment: NAME=VALUE (repeatable)");
  add_simulation_options(*sub, a->sim, a->output_times);
  sub->add_option("--out", a->out, "write the best values as a parameter file (for run/sweep --params)");
  sub->add_option("--json", a->json, "write the result as JSON");
  sub->add_flag("--quiet,-q", a->quiet, "no progress output");
  return [a]() { return tune(*a); };
}

}  // namespace blocksim::cli
