// What one simulation gives: the logged rows, the solver's statistics, the events and
// warnings, and the failure if any (rows stop there).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/solvers/solver.h"

namespace blocksim {

// One located zero crossing (an event), for the event log.
struct ZeroCrossingEvent {
  double time = 0;
  std::string block;    // block path, "plant/piston"
  std::string surface;  // surface name, "extended_stop" or "upper[2]"
  int direction = 0;    // +1 rising, -1 falling
};

struct SimulationResult {
  std::vector<std::string> columns;  // "time", then the logged columns
  std::vector<double> values;        // row-major, columns.size() per row
  std::string solver;
  std::string linear_solver;  // "dense", "band", "klu"; "" when the method has none
  std::string jacobian;       // "analytic", "fd"; "" when the method has none
  SolverStats stats;
  double solve_seconds = 0;
  std::optional<std::string> failure;  // set when the solver failed; rows stop there
  double failure_time = 0;
  std::vector<ZeroCrossingEvent> events;  // in time order
  std::vector<std::string> warnings;      // chattering guard, detection not available
  long sample_hits = 0;                   // instants with a discrete sample hit
  long mode_repairs = 0;  // modes found behind their signals at an output time (see simulate)

  size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  // One column by name; throws std::out_of_range naming it when absent.
  std::vector<double> column(const std::string& name) const;
};

}  // namespace blocksim
