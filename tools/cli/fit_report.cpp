#include "tools/cli/fit_report.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>

#include "framework/io/parameter_file.h"
#include "framework/io/plot.h"
#include "framework/text.h"
#include "tools/cli/progress_line.h"

namespace blocksim::cli {

namespace {

std::string method(const FitOptions& o) {
  return (o.global.empty() ? "" : o.global + "+") + (o.local_evals > 0 ? "bobyqa+" : "") + "levenberg-marquardt";
}

bool is_state(const std::string& name) { return name.rfind(kInitialStatePrefix, 0) == 0; }

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// "+0.707 K1 -0.707 K2": the parameters with a visible part in a weak direction.
std::string direction_text(const WeakDirection& w, const std::vector<TunedParameter>& params) {
  std::vector<std::string> parts;
  for (size_t j = 0; j < params.size(); ++j)
    if (std::abs(w.components[j]) > 0.05) {
      std::ostringstream s;
      s << std::showpos << std::fixed << std::setprecision(3) << w.components[j] << " " << params[j].name;
      parts.push_back(s.str());
    }
  return join(parts, " ");
}

// The model's figure of target k of experiment x, from its residual.
double target_figure(const FitExperiment& x, const ExperimentResiduals& e, size_t k) {
  size_t rows = x.data ? x.data->time().size() * x.matches.size() : 0;
  return x.targets[k].value + e.values[rows + k] * x.targets[k].scale / std::sqrt(x.weight);
}

double rms(const std::vector<double>& v) {
  double sum = 0;
  for (double r : v) sum += r * r;
  return v.empty() ? 0 : std::sqrt(sum / static_cast<double>(v.size()));
}

void print_parameters(std::ostream& out, const FitProblem& p, const FitResult& r) {
  const FitUncertainty& u = r.uncertainty;
  out << "  " << std::left << std::setw(18) << "parameter" << std::setw(14) << "estimate" << std::setw(14)
      << "std error" << std::setw(12) << "start" << "bounds\n";
  for (size_t j = 0; j < p.params.size(); ++j) {
    std::string se = std::isfinite(u.standard_errors[j]) ? g(u.standard_errors[j], 4) : "not determined";
    out << "  " << std::setw(18) << p.params[j].name << std::setw(14) << g(r.estimate[j]) << std::setw(14) << se
        << std::setw(12) << g(r.start[j]) << "[" << g(p.params[j].lower) << ", " << g(p.params[j].upper) << "]"
        << (r.at_bound[j] ? "  at bound" : "") << (u.unidentifiable[j] ? "  NOT IDENTIFIABLE" : "") << "\n";
  }
  out << std::right;
}

void print_correlation(std::ostream& out, const FitProblem& p, const FitResult& r) {
  if (p.params.size() < 2) return;
  out << "  correlation:\n    " << std::setw(14) << "";
  for (const auto& q : p.params) out << std::setw(9) << q.name.substr(0, 8);
  out << "\n";
  for (size_t j = 0; j < p.params.size(); ++j) {
    out << "    " << std::left << std::setw(14) << p.params[j].name.substr(0, 13) << std::right;
    for (size_t k = 0; k < p.params.size(); ++k) {
      double c = r.uncertainty.correlation[j][k];
      std::ostringstream s;
      if (std::isfinite(c)) s << std::fixed << std::setprecision(3) << c;
      else s << "-";
      out << std::setw(9) << s.str();
    }
    out << "\n";
  }
}

void print_experiments(std::ostream& out, const FitProblem& p, const FitResult& r) {
  out << "  per experiment at the estimate:\n";
  for (size_t i = 0; i < p.experiments.size(); ++i) {
    const FitExperiment& x = p.experiments[i];
    const ExperimentResiduals& e = r.experiments[i];
    out << "    " << x.label << ": " << e.values.size() << " residuals, RMS " << g(rms(e.values), 4)
        << (e.ok ? "" : " (failed: " + e.error + ")") << "\n";
    if (!e.ok) continue;
    for (size_t k = 0; k < x.targets.size(); ++k)
      out << "      " << x.targets[k].key << ": target " << g(x.targets[k].value, 5) << ", model "
          << g(target_figure(x, e, k), 5) << " (scale " << g(x.targets[k].scale, 3) << ")\n";
  }
}

}  // namespace

void print_fit_report(std::ostream& out, const FitProblem& p, const FitOptions& o, const FitResult& r, double wall) {
  const FitUncertainty& u = r.uncertainty;
  out << "fit: " << p.main_diagram->name() << ", " << p.params.size() << " parameters, " << p.experiments.size()
      << " experiment" << (p.experiments.size() == 1 ? "" : "s") << ", " << u.residuals << " residuals, "
      << method(o) << ": " << r.evaluations << " runs (" << r.failed_evaluations << " failed) in " << std::fixed
      << std::setprecision(1) << wall << " s\n" << std::defaultfloat;
  if (!r.global_stop.empty()) out << "  derivative-free stage: " << r.global_stop << "\n";
  out << "  levenberg-marquardt: " << r.iterations << " iterations, " << r.stop_reason << "\n";
  out << "  sum of squared residuals: start " << (r.start_ok ? g(r.start_cost) : "failed") << " -> " << g(r.cost);
  if (std::isfinite(u.residual_variance))
    out << "; residual standard deviation " << g(std::sqrt(u.residual_variance), 4) << " (" << u.residuals - u.parameters
        << " degrees of freedom)";
  out << "\n";
  print_parameters(out, p, r);
  print_correlation(out, p, r);
  for (const auto& w : u.weak_directions)
    out << "  not identifiable: the data fix almost nothing along " << direction_text(w, p.params)
        << " (singular value " << g(w.singular_value, 3) << " of the largest)\n";
  print_experiments(out, p, r);
}

void write_fit_parameters(std::ostream& out, const FitProblem& p, const FitOptions& o, const FitResult& r) {
  ParameterFile pf;
  pf.diagram = p.main_diagram->name();
  pf.doc = "fitted by blocksim fit";
  std::map<std::string, std::string> units;
  for (const auto& record : p.main_diagram->parameter_table(p.experiments.front().overrides))
    units[record.scope.empty() ? record.name : record.scope + "/" + record.name] = record.unit;
  for (size_t j = 0; j < p.params.size(); ++j) {
    const std::string& name = p.params[j].name;
    if (is_state(name)) {
      pf.states.push_back({name.substr(kInitialStatePrefix.size()), r.estimate[j], {}});
      pf.state_units.push_back("");
      continue;
    }
    double se = r.uncertainty.standard_errors[j];
    pf.entries.push_back({name, format_number(r.estimate[j]), units.count(name) ? units[name] : "",
                          "fitted in [" + format_number(p.params[j].lower) + ", " + format_number(p.params[j].upper) +
                              "] from " + format_number(p.params[j].start) + ", standard error " +
                              (std::isfinite(se) ? format_number(se) : "not determined") +
                              (r.uncertainty.unidentifiable[j] ? ", not identifiable" : ""),
                          0});
  }
  const size_t n = p.experiments.size();
  pf.tuning = {{"objective", "weighted least squares over " + std::to_string(n) + (n == 1 ? " experiment, " : " experiments, ") +
                                 std::to_string(r.uncertainty.residuals) + " residuals"},
               {"value", format_number(r.cost)},
               {"start_value", r.start_ok ? format_number(r.start_cost) : "infeasible"},
               {"evaluations", std::to_string(r.evaluations)},
               {"infeasible", std::to_string(r.failed_evaluations)},
               {"algorithm", method(o)},
               {"stop", r.stop_reason}};
  write_parameter_file(out, pf);
}

void write_fit_json(std::ostream& out, const FitProblem& p, const FitOptions& o, const FitResult& r, double wall) {
  const FitUncertainty& u = r.uncertainty;
  nlohmann::json j;
  j["diagram"] = p.main_diagram->name();
  j["method"] = method(o);
  j["runs"] = r.evaluations;
  j["failed_runs"] = r.failed_evaluations;
  j["iterations"] = r.iterations;
  j["global_stop"] = r.global_stop;
  j["stop"] = r.stop_reason;
  j["status"] = r.interrupted ? "interrupted" : "ok";  // interrupted: the best point so far, no standard errors
  j["wall_s"] = wall;
  j["residuals"] = u.residuals;
  j["start_cost"] = r.start_ok ? nlohmann::json(r.start_cost) : nlohmann::json(nullptr);
  j["cost"] = r.cost;
  j["residual_variance"] = number_or_null(u.residual_variance);
  j["singular_values"] = u.singular_values;
  for (size_t k = 0; k < p.params.size(); ++k) {
    nlohmann::json row = nlohmann::json::array();
    for (double c : u.correlation[k]) row.push_back(number_or_null(c));
    j["correlation"].push_back(row);
    j["parameters"].push_back({{"name", p.params[k].name},
                               {"estimate", r.estimate[k]},
                               {"standard_error", number_or_null(u.standard_errors[k])},
                               {"start", r.start[k]},
                               {"lower", p.params[k].lower},
                               {"upper", p.params[k].upper},
                               {"at_bound", bool(r.at_bound[k])},
                               {"identifiable", !u.unidentifiable[k]}});
  }
  for (const auto& w : u.weak_directions) j["weak_directions"].push_back({{"singular_value", w.singular_value},
                                                                          {"components", w.components}});
  for (size_t i = 0; i < p.experiments.size(); ++i) {
    const FitExperiment& x = p.experiments[i];
    nlohmann::json e = {{"label", x.label}, {"ok", r.experiments[i].ok}, {"rms_residual", rms(r.experiments[i].values)}};
    for (size_t k = 0; k < x.targets.size() && r.experiments[i].ok; ++k)
      e["targets"][x.targets[k].key] = {{"target", x.targets[k].value},
                                       {"model", target_figure(x, r.experiments[i], k)},
                                       {"scale", x.targets[k].scale}};
    j["experiments"].push_back(e);
  }
  out << j.dump(2) << "\n";
}

namespace {

// "closed_loop(ML=5)" -> "closed_loop_ML_5": a file name.
std::string file_stem(const std::string& label, size_t index) {
  std::string stem;
  for (char c : label) stem += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  while (!stem.empty() && stem.back() == '_') stem.pop_back();
  return std::to_string(index + 1) + "_" + stem;
}

void write_data_csv(std::ostream& out, const FitExperiment& x) {
  out << "time";
  for (const auto& m : x.matches) out << "," << m.column;
  out << "\n";
  const std::vector<double>& t = x.data->time();
  for (size_t i = 0; i < t.size(); ++i) {
    out << format_number(t[i]);
    for (const auto& m : x.matches) out << "," << format_number(x.data->column(m.column)[i]);
    out << "\n";
  }
}

}  // namespace

std::vector<std::string> write_fit_plots(const std::string& dir, const FitProblem& p, const FitResult& r,
                                         OutputSet& outputs) {
  std::vector<std::string> pngs;
  std::vector<std::string> names;
  for (const auto& q : p.params) names.push_back(q.name);
  for (size_t i = 0; i < p.experiments.size(); ++i) {
    const FitExperiment& x = p.experiments[i];
    if (!x.data || x.matches.empty()) continue;
    const std::string stem = (std::filesystem::path(dir) / file_stem(x.label, i)).string();
    AtomicFile& model_csv = outputs.add(stem + "_model.csv");
    AtomicFile& data_csv = outputs.add(stem + "_data.csv");
    const std::string png = outputs.claim(stem + ".png");
    write_csv(model_csv.stream(), run_fit_experiment(x, names, r.estimate).result);
    model_csv.finish();
    write_data_csv(data_csv.stream(), x);
    data_csv.finish();
    PlotSpec spec;
    spec.csv = model_csv.temporary_path();
    spec.png = png;
    spec.title = x.label + ": data and fitted model";
    for (const auto& m : x.matches)
      spec.panels.push_back({{{m.column, "data " + m.column, data_csv.temporary_path(), "black"},
                              {m.signal, "model " + m.signal, {}, "#d55e00"}},
                             m.signal,
                             std::nullopt});
    plot_csv(spec);
    pngs.push_back(stem + ".png");
  }
  return pngs;
}

}  // namespace blocksim::cli
