// How one simulation runs: span, output grid, solver settings, events. Plain data,
// filled by the XML loader and the command line; simulate() reads it.
#pragma once

#include <vector>

#include "framework/simulation/state_values.h"
#include "framework/solvers/solver.h"

namespace blocksim {

struct SimulationOptions {
  double t0 = 0.0;
  double t_end = 10.0;
  double output_interval = 1e-3;     // used when output_times is empty
  std::vector<double> output_times;  // explicit sample times, for runs spanning decades
  SolverOptions solver;
  bool progress = false;             // show progress on stderr (a terminal)
  // Zero-crossing detection: the solver locates each crossing and modes switch there.
  // Off (--no-zero-crossing), modes follow their signals at every evaluation, as in a
  // model without modes, and no event is detected (no reset, no event log).
  bool zero_crossing = true;
  // Chattering guard: a block whose crossings come this many times in a row, each
  // within chatter_interval of the previous one, has its detection suspended for the
  // rest of the run (its modes then follow its signals), with a warning.
  int max_consecutive_crossings = 1000;
  double chatter_interval = 1e-9;  // [s]
  // Initial states by name, over the model's own (run --initial): state_values.h.
  std::vector<StateValue> initial_values;
};

// Sample times for the options: the grid t0, t0+dt, ..., t_end, or the listed times.
// Throws InputError for a non-positive interval or listed times outside [t0, t_end].
std::vector<double> output_times(const SimulationOptions& options);

}  // namespace blocksim
