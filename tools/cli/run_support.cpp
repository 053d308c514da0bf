#include "tools/cli/run_support.h"

#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "framework/error.h"
#include "framework/expression.h"
#include "framework/simulation/validate.h"
#include "framework/studies/run_metrics.h"
#include "framework/solvers/solver.h"
#include "framework/text.h"

namespace blocksim::cli {

std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw InputError("--set expects NAME=VALUE, got '" + s + "'");
    out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return out;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  try {
    std::vector<double> values = evaluate_expressions(text, NameLookup{});
    for (double v : values)
      if (!std::isfinite(v)) throw InputError(option + ": '" + text + "' holds a value that is not finite");
    return values;
  } catch (const ParamError& e) {
    throw InputError(option + ": " + e.what());
  }
}

std::pair<double, double> parse_plot_range(const std::string& text) {
  const auto colon = text.find(':');
  const auto bad = [&](const std::string& why) {
    return InputError("--plot-range '" + text + "': " + why + " (expected T0:T1 in seconds, e.g. 0.4:0.6)");
  };
  if (colon == std::string::npos) throw bad("no ':'");
  double ends[2] = {0, 0};
  const std::string parts[2] = {text.substr(0, colon), text.substr(colon + 1)};
  for (int i = 0; i < 2; ++i) {
    try {
      size_t used = 0;
      ends[i] = std::stod(parts[i], &used);
      if (used != parts[i].size()) throw bad("'" + parts[i] + "' is not a number");
    } catch (const std::logic_error&) {
      throw bad("'" + parts[i] + "' is not a number");
    }
  }
  if (!std::isfinite(ends[0]) || !std::isfinite(ends[1]) || !(ends[0] < ends[1])) throw bad("needs finite T0 < T1");
  return {ends[0], ends[1]};
}

std::string default_output_path(const std::string& diagram, const std::string& ext) {
  return (std::filesystem::path("out") / std::filesystem::path(diagram).stem()).string() + ext;
}

namespace {
// --NAME VALUE for a solver choice: checked against its name table, parsed once here.
template <typename E>
void add_choice_option(CLI::App& app, const std::string& flag, std::optional<E>& target, const std::string& what) {
  app.add_option_function<std::string>(
         flag, [&target](const std::string& text) { target = parse_choice<E>(text); }, what + choice_help<E>())
      ->check(CLI::IsMember(choice_names<E>()));
}

// The range of simulation setting `name` (framework/simulation/validate.h) as a CLI11
// check, so "--rtol nan" fails as "--rtol 0" does, with the same words as the XML's.
CLI::Validator setting(const std::string& name) {
  return CLI::Validator(
      [name](std::string& text) -> std::string {
        double v = 0;
        try {
          size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "not a number: '" + text + "'";
        } catch (const std::exception&) {
          return "not a number: '" + text + "'";
        }
        return setting_problem(name, v);
      },
      "", name);
}
}  // namespace

std::ostream& report_stream(bool quiet) {
  static std::ostream discard(nullptr);  // no buffer: every write is dropped
  return quiet ? discard : std::cout;
}

CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && std::isfinite(v) && v > 0) return "";
        } catch (const std::exception&) {
        }
        return "must be a finite number > 0, got '" + text + "'";
      },
      "POSITIVE");
}

void add_simulation_options(CLI::App& app, SimulationOverrides& sim, std::string& output_times) {
  app.add_option("--t-end", sim.t_end, "end time [s]")->check(setting("t_end"));
  add_choice_option(app, "--solver", sim.solver, "");
  add_choice_option(app, "--linear-solver", sim.linear_solver, "cvode-bdf's linear solver: ");
  add_choice_option(app, "--jacobian", sim.jacobian, "cvode-bdf's Jacobian: ");
  app.add_option("--rtol", sim.rtol, "relative tolerance")->check(setting("rtol"));
  app.add_option("--atol", sim.atol, "absolute tolerance per unit of each state's nominal magnitude (default rtol)")
      ->check(setting("atol"));
  app.add_option("--output-interval", sim.output_interval, "output grid step [s] (default 1e-3)")
      ->check(setting("output_interval"));
  app.add_option("--output-times", output_times, "comma-separated output times [s], instead of a grid");
  app.add_option("--max-step", sim.max_step, "largest solver step [s]")->check(setting("max_step"));
  app.add_flag("--no-zero-crossing", sim.no_zero_crossing,
               "no zero-crossing detection: modes follow their signals at every evaluation, no event is located");
  app.add_option("--max-consecutive-crossings", sim.max_consecutive_crossings,
                 "chattering guard: suspend a block's detection after this many crossings in a row, each within "
                 "1e-9 s of the previous (default 1000)")
      ->check(setting("max_consecutive_crossings"));
  app.add_option("--fixed-step", sim.fixed_step, "rk4 step [s]")->check(setting("fixed_step"));
}

void add_metric_options(CLI::App& app, MetricArgs& m, const std::string& where) {
  app.add_option("--metrics", m.set,
                 "step | tracking: performance metrics of --signal against --ref, every time from the step" + where);
  app.add_option("--signal", m.signal,
                 "logged column the metrics judge (default: NAME for a reference NAME_ref, else the one other column)");
  app.add_option("--ref", m.reference,
                 "logged reference column (default: the one named ref, setpoint, NAME_ref or ref_NAME)");
  app.add_option("--ref-value", m.ref_value, "a constant reference instead of a column")->check(CLI::Number);
  app.add_option("--step-time", m.step_time,
                 "the step's instant [s] (default: the reference's first sample off its initial value)");
}

namespace {
nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json summary_json(const RunOutcome& o) {
  const SimulationResult& r = o.result;
  nlohmann::json j;
  j["diagram"] = o.diagram_name;
  j["file"] = o.file;
  nlohmann::json params = nlohmann::json::object();
  for (const auto& p : o.parameters) params[p.name] = {{"value", p.value}, {"unit", p.unit}, {"expression", p.text}};
  j["parameters"] = params;
  j["simulation"] = {{"t_start", o.options.t0},
                     {"t_end", o.options.t_end},
                     {"output_interval", o.options.output_times.empty() ? nlohmann::json(o.options.output_interval)
                                                                        : nlohmann::json(nullptr)},
                     {"rows", r.rows()},
                     {"blocks", o.num_blocks},
                     {"states", o.num_states}};
  j["solver"] = {{"name", r.solver},
                 {"linear_solver", r.linear_solver.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.linear_solver)},
                 {"jacobian", r.jacobian.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.jacobian)},
                 {"jac_s", r.stats.jac_seconds},
                 {"rtol", o.options.solver.rtol},
                 {"atol", o.options.solver.atol > 0 ? o.options.solver.atol : o.options.solver.rtol},
                 {"steps", r.stats.steps},
                 {"rhs_evals", r.stats.rhs_evals},
                 {"jac_evals", r.stats.jac_evals},
                 {"error_test_failures", r.stats.error_test_failures},
                 {"nonlinear_failures", r.stats.nonlinear_failures},
                 {"restarts", r.stats.restarts}};
  j["events"] = {{"zero_crossing", o.options.zero_crossing},
                 {"crossings", r.events.size()},
                 {"sample_hits", r.sample_hits},
                 {"mode_repairs", r.mode_repairs},
                 {"root_evals", r.stats.root_evals}};
  j["warnings"] = r.warnings;
  j["algebraic_loops"] = o.algebraic_loops;
  j["wall_s"] = {{"load", o.load_seconds}, {"solve", r.solve_seconds}, {"write", o.write_seconds},
                 {"plot", o.plot_seconds}};
  j["status"] = r.failure ? "failed" : o.interrupted ? "interrupted" : o.stopped ? "stopped" : "ok";
  if (r.failure) j["failure"] = {{"time", r.failure_time}, {"message", *r.failure}};
  // The time reached: the last row's (the rows are complete up to it).
  if (o.interrupted)
    j["interrupted"] = {{"signal", o.interrupted == SIGINT ? "SIGINT" : o.interrupted == SIGTERM ? "SIGTERM" : "other"},
                        {"phase", o.interrupted_phase},
                        {"time", r.end_time}};
  j["columns"] = r.columns;
  j["units"] = o.units;
  return j;
}

namespace {
// The keys of metrics_json that say what the figures were measured against.
bool is_metric_context(const std::string& key) {
  for (const char* k : {"kind", "signal", "reference", "ref_value", "step_time_s", "step_from"})
    if (key == k) return true;
  return false;
}
}  // namespace

nlohmann::json metrics_json(const SimulationResult& r, const MetricArgs& request) {
  return metrics_json(request.set, [&] { return measure_metrics(request, r); });
}

nlohmann::json metrics_json(const std::string& set, const std::function<MetricReport()>& measure) {
  const MetricReport report = for_option("--metrics " + set, [&] {
    try {
      return measure();
    } catch (const InputError& e) {
      throw InputError(e.where(), e.message() + " (choose with --signal, --ref, --ref-value, --step-time)");
    }
  });
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : report.values) j[key] = optional_number(value);
  const MetricRequest& q = report.request;
  j["kind"] = q.set;
  j["signal"] = q.signal;
  j["reference"] = q.ref_value ? nlohmann::json(nullptr) : nlohmann::json(q.reference);
  j["ref_value"] = q.ref_value ? nlohmann::json(*q.ref_value) : nlohmann::json(nullptr);
  j["step_time_s"] = report.step.time;
  j["step_from"] = q.step_time ? "given" : report.step_found ? "reference" : "first sample";
  return j;
}

namespace {
// The algebraic loops the solver settles at every step (IDA, as algebraic unknowns),
// named by their signals: a loop a user did not mean to draw is a common surprise.
void print_algebraic_loops(std::ostream& out, const RunOutcome& o) {
  constexpr size_t kShown = 5;
  const auto& loops = o.algebraic_loops;
  if (loops.empty()) return;
  out << "  warning: " << loops.size() << " algebraic loop" << (loops.size() == 1 ? "" : "s") << ", solved by "
      << o.result.solver << " at every step:\n";
  for (size_t k = 0; k < loops.size() && k < kShown; ++k) out << "    " << loops[k] << "\n";
  if (loops.size() > kShown) out << "    ... and " << loops.size() - kShown << " more (blocksim check lists them)\n";
}
}  // namespace

void print_summary(std::ostream& out, const RunOutcome& o, const std::string& csv, const nlohmann::json& metrics) {
  const SimulationResult& r = o.result;
  out << o.diagram_name << ": " << o.num_blocks << " blocks, " << o.num_states << " states, t = " << o.options.t0
      << " .. " << o.options.t_end << " s, " << r.rows() << " rows -> " << csv << "\n";
  out << "  solver " << r.solver << (r.linear_solver.empty() ? "" : " (" + r.linear_solver + ")") << ": " << r.stats.steps << " steps, " << r.stats.rhs_evals << " rhs evals, "
      << r.stats.jac_evals << " Jacobians" << (r.jacobian.empty() ? "" : " (" + r.jacobian + ")") << ", " << r.stats.error_test_failures << " error-test fails, "
      << r.stats.nonlinear_failures << " nonlinear fails, " << r.stats.restarts << " restarts\n";
  print_algebraic_loops(out, o);
  if (!r.events.empty() || r.sample_hits > 0)
    out << "  events: " << r.events.size() << " zero crossings, " << r.sample_hits << " sample hits\n";
  if (!o.options.zero_crossing)
    out << "  events: zero-crossing detection off: modes follow their signals, no event is located\n";
  out << std::fixed << std::setprecision(4) << "  wall: load " << o.load_seconds << " s, solve " << r.solve_seconds
      << " s, write " << o.write_seconds << " s";
  if (o.plot_seconds > 0) out << ", plot " << o.plot_seconds << " s";
  out << "\n" << std::defaultfloat;
  if (!metrics.is_null()) {
    const std::string reference = metrics["ref_value"].is_null()
                                      ? metrics["reference"].get<std::string>()
                                      : message_number(metrics["ref_value"].get<double>()) + " (constant)";
    out << "  metrics (" << metrics["kind"].get<std::string>() << ", " << metrics["signal"].get<std::string>()
        << " vs " << reference << ", from the step at " << message_number(metrics["step_time_s"].get<double>())
        << " s):";
    for (const auto& [k, v] : metrics.items()) {
      if (is_metric_context(k)) continue;
      std::string text = "n/a";
      if (v.is_number()) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.4g", v.get<double>());
        text = buffer;
      }
      out << " " << k << "=" << text;
    }
    out << "\n";
  }
}

}  // namespace blocksim::cli
