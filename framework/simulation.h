// The simulation loop: initial states, smooth segments between the sources'
// discontinuities (the solver is stopped and restarted at each), and sampling of the
// logged signals at the output times from the solver's interpolant.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/compiled_model.h"
#include "framework/solver.h"

namespace blocksim {

struct SimulationOptions {
  double t0 = 0.0;
  double t_end = 10.0;
  double output_interval = 1e-3;     // used when output_times is empty
  std::vector<double> output_times;  // explicit sample times, for runs spanning decades
  SolverOptions solver;
  bool progress = false;             // show progress on stderr (a terminal)
};

struct SimulationResult {
  std::vector<std::string> columns;  // "time", then the logged columns
  std::vector<double> values;        // row-major, columns.size() per row
  std::string solver;
  std::string linear_solver;  // "dense", "band", "klu"; "" when the method has none
  SolverStats stats;
  double solve_seconds = 0;
  std::optional<std::string> failure;  // set when the solver failed; rows stop there
  double failure_time = 0;

  size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  // One column by name; throws std::out_of_range naming it when absent.
  std::vector<double> column(const std::string& name) const;
};

// Sample times for the options: the grid t0, t0+dt, ..., t_end, or the listed times.
// Throws InputError for a non-positive interval or listed times outside [t0, t_end].
std::vector<double> output_times(const SimulationOptions& options);

// Runs the model. Solver failures do not throw: the result keeps the rows up to the
// failure and says why; bad options throw InputError.
SimulationResult simulate(CompiledModel& model, const SimulationOptions& options);

}  // namespace blocksim
