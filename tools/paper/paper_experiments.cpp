#include "tools/paper/paper_experiments.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "framework/studies/batch.h"
#include "framework/error.h"
#include "framework/io/parameter_file.h"

namespace blocksim::paper {

namespace fs = std::filesystem;

std::string key(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

namespace {

struct Planned {
  Run run;
  RunRequest request;
};

Planned plan(const Options& o, std::string name, std::string experiment, std::string controller,
             const std::string& diagram, double ML, double f,
             std::vector<std::pair<std::string, std::string>> sets) {
  Planned p;
  p.run.name = std::move(name);
  p.run.experiment = std::move(experiment);
  p.run.controller = controller;
  p.run.ML = ML;
  p.run.f = f;
  p.request.diagram = (fs::path(o.diagram_dir) / diagram).string();
  sets.emplace_back("ML", key(ML));
  // A subsystem's parameters (plant/Fc) apply to every run, the diagram's own (the
  // gains) to the closed loops only: the open-loop diagrams have none.
  for (const auto& m : o.model_overrides)
    if (controller != "open" || m.first.find('/') != std::string::npos) sets.push_back(m);
  if (controller != "open") {
    for (const auto& g : o.gain_overrides)
      if (controller == "cascade" || g.first != "Kv") sets.push_back(g);
    const auto& own = controller == "cascade" ? o.cascade_gain_overrides : o.pid_gain_overrides;
    sets.insert(sets.end(), own.begin(), own.end());
  }
  p.request.load.overrides = std::move(sets);
  return p;
}

std::vector<Planned> plan_all(const Options& o) {
  std::vector<Planned> plans;
  for (double ML : kMasses)
    for (const auto& c : kControllers)
      plans.push_back(plan(o, "e2_" + c + "_ML" + key(ML), "E2", c, "closed_loop_" + c + ".xml", ML, 0, {}));
  for (double ML : kMasses)
    for (double f : kFrequencies)
      for (const auto& c : kControllers)
        plans.push_back(plan(o, "e3_" + c + "_ML" + key(ML) + "_f" + key(f), "E3", c, "tracking_" + c + ".xml", ML,
                             f, {{"f", key(f)}}));
  if (o.with_figure_runs) {
    plans.push_back(plan(o, "e1a_open_loop_step", "E1a", "open", "open_loop_step.xml", 2.5, 0, {}));
    plans.push_back(plan(o, "e1b_open_loop_sine", "E1b", "open", "open_loop_sine.xml", 2.5, 0, {}));
    for (const auto& c : kControllers)
      plans.push_back(plan(o, "e4_" + c, "E4", c, "varying_frequency_" + c + ".xml", 2.5, 0, {}));
  }
  return plans;
}

const Run* find(const Study& s, const std::string& name) {
  for (const auto& r : s.runs)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace

Study run_study(const Options& o) {
  auto start = std::chrono::steady_clock::now();
  std::vector<Planned> plans = plan_all(o);
  std::vector<RunRequest> requests;
  for (const auto& p : plans) requests.push_back(p.request);
  std::vector<BatchItem> items = run_batch(requests, o.jobs);

  Study study;
  for (size_t i = 0; i < plans.size(); ++i) {
    if (!items[i].outcome) throw InputError(plans[i].run.name + ": " + items[i].error);
    const SimulationResult& r = items[i].outcome->result;
    if (r.failure) throw SolverError(r.failure_time, plans[i].run.name + ": " + *r.failure);
    Run run = std::move(plans[i].run);
    run.outcome = std::move(*items[i].outcome);
    study.runs.push_back(std::move(run));
  }
  for (const auto& run : study.runs) {
    const SimulationResult& r = run.outcome.result;
    if (run.experiment == "E2") {
      std::vector<double> t = r.column("time"), x = r.column("x"), xr = r.column("x_ref");
      study.table2.push_back({run.ML, run.controller, metrics::step_metrics(t, x, xr.back(), x.front(), 1.0)});
    }
  }
  for (double ML : kMasses)
    for (double f : kFrequencies) {
      TrackingRow row{ML, f, 0, 0};
      for (const auto& c : kControllers) {
        const Run* run = find(study, "e3_" + c + "_ML" + key(ML) + "_f" + key(f));
        const SimulationResult& r = run->outcome.result;
        double rmse_mm = 1e3 * metrics::rmse(r.column("time"), r.column("e"));
        (c == "cascade" ? row.rmse_cascade_mm : row.rmse_pid_mm) = rmse_mm;
      }
      study.table3.push_back(row);
    }
  study.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return study;
}

namespace {
std::string fixed(const std::optional<double>& v, int digits, const char* missing = "not settled") {
  if (!v) return missing;
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << *v;
  return s.str();
}
}  // namespace

void print_tables(std::ostream& out, const Study& s) {
  out << "Table 2: step response, x_ref = 0.35 m from x(0) = 0.25 m (E2; cascade 10 s, PID 15 s)\n";
  out << "  ML [kg]  controller  rise time [s]  settling time [s]  overshoot [%]  ess [mm]\n";
  for (const auto& row : s.table2) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-7s  %-10s  %13s  %17s  %13.2f  %8.3f\n", key(row.ML).c_str(),
                  row.controller.c_str(), fixed(row.m.rise_time, 3, "n/a").c_str(),
                  fixed(row.m.settling_time, 3).c_str(), row.m.overshoot_percent, 1e3 * row.m.steady_state_error);
    out << line;
  }
  out << "\nTable 3: tracking RMSE [mm], x_ref = 0.25 + 0.1 sin(2 pi f t) m over 10 s (E3)\n";
  out << "  ML [kg]  f [Hz]  cascade     PID\n";
  for (const auto& row : s.table3) {
    char line[120];
    std::snprintf(line, sizeof line, "  %-7s  %-6s  %7.3f  %7.3f\n", key(row.ML).c_str(), key(row.f).c_str(),
                  row.rmse_cascade_mm, row.rmse_pid_mm);
    out << line;
  }
}

void use_calibrated_model(Options& o) {
  o.model_overrides = read_parameter_file((fs::path(o.diagram_dir) / "calibrated_model.xml").string()).overrides();
}

void use_tuned_gains(Options& o) {
  o.cascade_gain_overrides = read_parameter_file((fs::path(o.diagram_dir) / "tuned_gains_cascade.xml").string()).overrides();
  o.pid_gain_overrides = read_parameter_file((fs::path(o.diagram_dir) / "tuned_gains_pid.xml").string()).overrides();
}

void print_comparison(std::ostream& out, const Study& p, const Study& t) {
  print_comparison(out, {{"paper", &p}, {"tuned", &t}}, false);
}

const std::vector<PublishedStepRow>& published_table2() {
  static const std::vector<PublishedStepRow> rows{
      {2.5, "cascade", 0.280, 1.270, 7.801, 0.029}, {2.5, "pid", 0.230, 12.120, 35.501, 5.002},
      {5.0, "cascade", 0.290, 1.302, 8.670, 0.033}, {5.0, "pid", 0.210, 9.350, 35.301, 5.030},
      {8.0, "cascade", 0.290, 1.204, 7.806, 0.039}, {8.0, "pid", 0.191, 5.610, 35.404, 8.210}};
  return rows;
}

namespace {

void print_step_row(std::ostream& out, const StepRow& row, const std::string& label, int width) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-7s  %-10s  %-*s  %13s  %17s  %13.2f  %8.3f\n", key(row.ML).c_str(),
                row.controller.c_str(), width, label.c_str(), fixed(row.m.rise_time, 3, "n/a").c_str(),
                fixed(row.m.settling_time, 3).c_str(), row.m.overshoot_percent, 1e3 * row.m.steady_state_error);
  out << line;
}

void print_published_row(std::ostream& out, double ML, const std::string& controller, int width) {
  for (const auto& p : published_table2())
    if (p.ML == ML && p.controller == controller) {
      char line[200];
      std::snprintf(line, sizeof line, "  %-7s  %-10s  %-*s  %13.3f  %17.3f  %13.2f  %8.3f\n", key(ML).c_str(),
                    controller.c_str(), width, "published", p.rise_time, p.settling_time, p.overshoot_percent,
                    p.ess_mm);
      out << line;
    }
}

}  // namespace

void print_comparison(std::ostream& out, const std::vector<std::pair<std::string, const Study*>>& studies,
                      bool with_published) {
  int width = with_published ? 9 : 5;
  for (const auto& [label, s] : studies) width = std::max(width, static_cast<int>(label.size()));
  const Study& first = *studies.front().second;
  out << "Table 2: step response, x_ref = 0.35 m from x(0) = 0.25 m (E2; cascade 10 s, PID 15 s)\n";
  char head[200];
  std::snprintf(head, sizeof head, "  ML [kg]  controller  %-*s  rise time [s]  settling time [s]  overshoot [%%]  ess [mm]\n",
                width, with_published ? "model" : "gains");
  out << head;
  for (size_t i = 0; i < first.table2.size(); ++i) {
    if (with_published) print_published_row(out, first.table2[i].ML, first.table2[i].controller, width);
    for (const auto& [label, s] : studies)
      if (i < s->table2.size()) print_step_row(out, s->table2[i], label, width);
  }
  out << "\nTable 3: tracking RMSE [mm], x_ref = 0.25 + 0.1 sin(2 pi f t) m over 10 s (E3)\n";
  std::string labels;
  for (const auto& [label, s] : studies) labels += "  " + std::string(static_cast<size_t>(std::max(0, 7 - static_cast<int>(label.size()))), ' ') + label;
  out << "                 cascade" << std::string(labels.size() > 7 ? labels.size() - 7 : 0, ' ') << "PID\n";
  out << "  ML [kg]  f [Hz]" << labels << " " << labels << "\n";
  for (size_t i = 0; i < first.table3.size(); ++i) {
    char line[64];
    std::snprintf(line, sizeof line, "  %-7s  %-6s", key(first.table3[i].ML).c_str(), key(first.table3[i].f).c_str());
    out << line;
    for (bool cascade : {true, false}) {
      if (!cascade) out << " ";
      for (const auto& [label, s] : studies) {
        std::snprintf(line, sizeof line, "  %*.3f", std::max(7, static_cast<int>(label.size())),
                      cascade ? s->table3[i].rmse_cascade_mm : s->table3[i].rmse_pid_mm);
        out << line;
      }
    }
    out << "\n";
  }
}

nlohmann::json tables_json(const Study& s) {
  nlohmann::json t2 = nlohmann::json::object(), t3 = nlohmann::json::object();
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  for (const auto& row : s.table2)
    t2[key(row.ML)][row.controller] = {{"tr", opt(row.m.rise_time)},
                                       {"ts", opt(row.m.settling_time)},
                                       {"os", row.m.overshoot_percent},
                                       {"ess_mm", 1e3 * row.m.steady_state_error}};
  for (const auto& row : s.table3) t3[key(row.ML)][key(row.f)] = {row.rmse_cascade_mm, row.rmse_pid_mm};
  return {{"table2", t2}, {"table3_rmse_mm", t3}, {"wall_s", s.wall_seconds}};
}

}  // namespace blocksim::paper
