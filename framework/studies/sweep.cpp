#include "framework/studies/sweep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/io/run_file_writer.h"
#include "framework/studies/batch.h"
#include "framework/studies/run_metrics.h"
#include "framework/io/output_files.h"
#include "framework/io/parameter_file.h"

namespace blocksim {

namespace {

// Uniform in [0, 1) with 53 random bits.
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double draw(const Distribution& d, std::mt19937_64& g) {
  if (d.kind == Distribution::Kind::Uniform) return d.a + (d.b - d.a) * unit(g);
  double u1 = 1.0 - unit(g), u2 = unit(g);  // u1 in (0, 1]
  return d.a + d.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

std::vector<SweepRun> plan_sweep(const SweepSpec& spec) {
  // Counted before anything is drawn, in doubles: a product of sizes may overflow an int.
  double planned = std::max(1, spec.monte_carlo);
  for (const auto& axis : spec.grid) planned *= static_cast<double>(axis.values.size());
  if (planned > kMaxSweepRuns) {
    std::ostringstream s;
    s << "the sweep plans " << planned << " runs (grid points x Monte Carlo samples), more than the limit of "
      << kMaxSweepRuns << " (each run's values and summary row are held in memory until the results are written)";
    throw InputError(s.str());
  }
  std::vector<Overrides> samples{{}};
  if (spec.monte_carlo > 0) {
    samples.clear();
    std::mt19937_64 g(spec.seed);
    for (int j = 0; j < spec.monte_carlo; ++j) {
      Overrides s;
      for (const auto& d : spec.distributions) s.emplace_back(d.name, format_number(draw(d, g)));
      samples.push_back(std::move(s));
    }
  }
  std::vector<Overrides> points{{}};
  for (const auto& axis : spec.grid) {
    std::vector<Overrides> next;
    for (const auto& p : points)
      for (const auto& v : axis.values) {
        Overrides q = p;
        q.emplace_back(axis.name, v);
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  std::vector<SweepRun> runs;
  for (const auto& p : points)
    for (const auto& s : samples) {
      SweepRun r;
      r.index = runs.size();
      r.values = p;
      r.values.insert(r.values.end(), s.begin(), s.end());
      runs.push_back(std::move(r));
    }
  return runs;
}

std::string kept_run_path(const SweepSpec& spec, size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "run_%04zu.", index);
  return (std::filesystem::path(spec.keep_runs_dir) / (name + spec.keep_runs_format)).string();
}

namespace {
// A finished run's series, with what it set, as DIR/run_NNNN.EXT.
void keep_run(const SweepSpec& spec, const SweepRow& row, const RunOutcome& o) {
  std::string values;
  for (const auto& [name, value] : row.run.values) values += (values.empty() ? "" : "; ") + name + "=" + value;
  write_run_file(kept_run_path(spec, row.run.index), o.result, o.units,
                 {{"run", std::to_string(row.run.index)}, {"parameters", values}, {"status", row.status}});
}
}  // namespace

SweepRow run_sweep_row(const DiagramTemplate& diagram, const SweepSpec& spec, const SweepRun& run) {
  SweepRow row;
  row.run = run;
  row.metrics.assign(spec.metrics.empty() ? 0 : metric_names(spec.metrics).size(), std::nullopt);
  if (interrupt_requested()) {
    row.status = "interrupted";
    row.message = "not run: the sweep was interrupted";
    return row;
  }
  try {
    RunOutcome o = diagram.run(row.run.values, spec.simulation);
    row.stats = o.result.stats;
    row.solve_seconds = o.result.solve_seconds;
    row.load_seconds = o.load_seconds;
    if (o.result.interrupted) {
      row.status = "interrupted";
      row.message = "interrupted at t = " + format_number(o.result.end_time);
      return row;
    }
    if (o.result.failure) {
      row.status = "failed";
      row.message = "solver failed at t = " + format_number(o.result.failure_time) + ": " + *o.result.failure;
    } else {
      row.status = "ok";
      if (!row.metrics.empty()) {
        const MetricRequest request{spec.metrics, spec.signal, spec.reference, spec.ref_value, spec.step_time};
        std::vector<std::optional<double>> values;
        for (const auto& keyed : measure_metrics(request, o.result).values) values.push_back(keyed.second);
        row.metrics = std::move(values);
      }
    }
    if (!spec.keep_runs_dir.empty()) keep_run(spec, row, o);
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = e.what();
  }
  return row;
}

std::vector<SweepRow> run_sweep(const DiagramTemplate& diagram, const SweepSpec& spec,
                                const std::function<void(size_t, size_t)>& done) {
  std::vector<SweepRun> runs = plan_sweep(spec);
  std::vector<SweepRow> rows(runs.size());
  std::atomic<size_t> finished{0};
  parallel_for(runs.size(), spec.jobs, [&](size_t i) {
    rows[i] = run_sweep_row(diagram, spec, runs[i]);
    if (done) done(++finished, runs.size());
  });
  return rows;
}

std::vector<std::string> swept_names(const SweepSpec& spec) {
  std::vector<std::string> names;
  for (const auto& a : spec.grid) names.push_back(a.name);
  for (const auto& d : spec.distributions) names.push_back(d.name);
  return names;
}

std::vector<std::string> sweep_columns(const SweepSpec& spec) {
  std::vector<std::string> columns{"run"};
  for (const auto& n : swept_names(spec)) columns.push_back(n);
  columns.insert(columns.end(), {"status", "error"});
  if (!spec.metrics.empty())
    for (const auto& m : metric_names(spec.metrics)) columns.push_back(m);
  for (const char* s : solver_statistic_names()) columns.push_back(s);
  return columns;
}

const std::vector<const char*>& solver_statistic_names() {
  static const std::vector<const char*> names{"steps",        "rhs_evals",          "jac_evals",
                                              "error_test_failures", "nonlinear_failures", "restarts"};
  return names;
}

std::vector<double> solver_statistic_values(const SolverStats& s) {
  return {static_cast<double>(s.steps),       static_cast<double>(s.rhs_evals),
          static_cast<double>(s.jac_evals),   static_cast<double>(s.error_test_failures),
          static_cast<double>(s.nonlinear_failures), static_cast<double>(s.restarts)};
}

void write_sweep_csv(const std::string& path, const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  const std::vector<std::string> columns = sweep_columns(spec);
  for (size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << csv_field(columns[c]);
  out << "\n";
  for (const auto& r : rows) {
    out << r.run.index;
    for (const auto& [name, value] : r.run.values) out << "," << csv_field(value);
    out << "," << r.status << "," << csv_field(r.message);
    for (const auto& m : r.metrics) out << "," << (m ? number(*m) : "");
    const SolverStats& s = r.stats;
    out << "," << s.steps << "," << s.rhs_evals << "," << s.jac_evals << "," << s.error_test_failures << ","
        << s.nonlinear_failures << "," << s.restarts << "\n";
  }
  file.commit();
}

}  // namespace blocksim
