// Parameter sweeps: a grid (every combination of listed values) and/or Monte Carlo
// samples (values drawn from distributions with a fixed seed), each run an
// independent instance of one DiagramTemplate, run on a pool of threads.
//
// Determinism: the list of runs and every sampled value are fixed before any run
// starts (from the seed alone), each run owns its blocks, compiled model and solver,
// and rows are stored by run index, so the results are the same for any number of
// threads. Sampling uses std::mt19937_64, whose sequence the C++ standard fixes, and
// its own uniform/normal transforms (Box-Muller), not the library's unspecified
// distributions, so a seed gives the same values on every platform.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "framework/studies/diagram_template.h"
#include "framework/solvers/solver.h"

namespace blocksim {

struct GridAxis {
  std::string name;
  std::vector<std::string> values;  // expression texts, as --set takes them
};

struct Distribution {
  enum class Kind { Normal, Uniform };
  std::string name;
  Kind kind = Kind::Normal;
  double a = 0, b = 1;  // normal: mean, standard deviation; uniform: low, high
};

// The most runs one sweep plans: every run's values and summary row are held in
// memory until the results file is written (about 1 kB each: 1 GB at the limit).
inline constexpr double kMaxSweepRuns = 1e6;

struct SweepSpec {
  std::vector<GridAxis> grid;  // first axis varies slowest
  int monte_carlo = 0;         // samples per grid point; 0: none
  std::vector<Distribution> distributions;
  std::uint64_t seed = 1;
  SimulationOverrides simulation;
  std::string metrics;  // "", "step" or "tracking" (see metric_values)
  std::string signal = "x", reference = "x_ref";  // "" : found (resolve_metric_columns)
  std::optional<double> ref_value, step_time;      // a constant reference; the step's instant [s]
  int jobs = 0;  // 0: one per core
  // Keep every finished run's time series as DIR/run_NNNN.EXT (EXT: csv, h5 or mat;
  // framework/io/run_file_writer.h); "" keeps none.
  std::string keep_runs_dir;
  std::string keep_runs_format = "csv";
};

// The file a kept run's series goes to: DIR/run_0007.csv.
std::string kept_run_path(const SweepSpec& spec, size_t index);

// One planned run: its index and the values it sets (grid axes, then distributions).
struct SweepRun {
  size_t index = 0;
  Overrides values;
};

struct SweepRow {
  SweepRun run;
  // "ok", "failed" (solver), "error" (the run could not start), "interrupted" (a
  // stop request cut it short or came before it started: not journalled, so
  // --resume runs it)
  std::string status;
  std::string message;
  std::vector<std::optional<double>> metrics;  // per metric_names(spec.metrics)
  SolverStats stats;
  double solve_seconds = 0, load_seconds = 0;
};

// Grid points x Monte Carlo samples: sample j is the same for every grid point
// (common random numbers). A spec with neither gives one run.
std::vector<SweepRun> plan_sweep(const SweepSpec& spec);

// One planned run as its row; never throws for a failing run (the row says why).
SweepRow run_sweep_row(const DiagramTemplate& diagram, const SweepSpec& spec, const SweepRun& run);

// Runs the plan; never throws for a failing run (it becomes a row saying why).
// `done` is called after each run with the number finished so far (from any thread).
std::vector<SweepRow> run_sweep(const DiagramTemplate& diagram, const SweepSpec& spec,
                                const std::function<void(size_t done, size_t total)>& done = {});

// The parameters a run sets, in the order of its values: grid axes, then distributions.
std::vector<std::string> swept_names(const SweepSpec& spec);
// The columns of the sweep's table (and CSV header): run, the swept parameters,
// status, error, the metrics, then the solver statistics.
std::vector<std::string> sweep_columns(const SweepSpec& spec);
// The solver statistics of the table, by name and value, in its order.
const std::vector<const char*>& solver_statistic_names();
std::vector<double> solver_statistic_values(const SolverStats& stats);

// CSV: run, the swept parameters, status, error, the metrics, then the solver
// statistics. Wall times are left out so the file depends only on the inputs.
void write_sweep_csv(const std::string& path, const SweepSpec& spec, const std::vector<SweepRow>& rows);

}  // namespace blocksim
