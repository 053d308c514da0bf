#include "tools/paper/paper_experiments.h"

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

void use_tuned_gains(Options& o) {
  o.cascade_gain_overrides = read_parameter_file((fs::path(o.diagram_dir) / "tuned_gains_cascade.xml").string()).overrides();
  o.pid_gain_overrides = read_parameter_file((fs::path(o.diagram_dir) / "tuned_gains_pid.xml").string()).overrides();
}

void print_comparison(std::ostream& out, const Study& p, const Study& t) {
  out << "Table 2: step response, x_ref = 0.35 m from x(0) = 0.25 m (E2; cascade 10 s, PID 15 s)\n";
  out << "  ML [kg]  controller  gains  rise time [s]  settling time [s]  overshoot [%]  ess [mm]\n";
  for (size_t i = 0; i < p.table2.size() && i < t.table2.size(); ++i)
    for (const auto* row : {&p.table2[i], &t.table2[i]}) {
      char line[160];
      std::snprintf(line, sizeof line, "  %-7s  %-10s  %-5s  %13s  %17s  %13.2f  %8.3f\n", key(row->ML).c_str(),
                    row->controller.c_str(), row == &p.table2[i] ? "paper" : "tuned",
                    fixed(row->m.rise_time, 3, "n/a").c_str(), fixed(row->m.settling_time, 3).c_str(),
                    row->m.overshoot_percent, 1e3 * row->m.steady_state_error);
      out << line;
    }
  out << "\nTable 3: tracking RMSE [mm], x_ref = 0.25 + 0.1 sin(2 pi f t) m over 10 s (E3)\n";
  out << "                   cascade gains      PID gains\n";
  out << "  ML [kg]  f [Hz]  paper    tuned     paper    tuned\n";
  for (size_t i = 0; i < p.table3.size() && i < t.table3.size(); ++i) {
    char line[120];
    std::snprintf(line, sizeof line, "  %-7s  %-6s  %7.3f  %7.3f   %7.3f  %7.3f\n", key(p.table3[i].ML).c_str(),
                  key(p.table3[i].f).c_str(), p.table3[i].rmse_cascade_mm, t.table3[i].rmse_cascade_mm,
                  p.table3[i].rmse_pid_mm, t.table3[i].rmse_pid_mm);
    out << line;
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
