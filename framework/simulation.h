// The simulation loop: initial states, smooth segments between the sources'
// discontinuities (the solver is stopped and restarted at each), and sampling of the
// logged signals at the output times from the solver's interpolant.
//
// Events and discrete time. The segment ends are the sources' discontinuities, the
// sample hits of every discrete rate, and the zero crossings the solver locates. At
// each such instant, in this order: the discrete blocks at a hit compute their
// outputs and the modes are updated, repeatedly until no mode changes; surfaces that
// changed sign across the instant (a located root, or a jump) are logged as events
// and their blocks' on_crossing may reset states (then the modes settle again); the
// discrete blocks at a hit update their states; the solver restarts. An output time
// that falls on an instant records the values just after it (the right limit).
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
  // Zero-crossing detection: the solver locates each crossing and modes switch there.
  // Off (--no-zero-crossing), modes follow their signals at every evaluation, as in a
  // model without modes, and no event is detected (no reset, no event log).
  bool zero_crossing = true;
  // Chattering guard: a block whose crossings come this many times in a row, each
  // within chatter_interval of the previous one, has its detection suspended for the
  // rest of the run (its modes then follow its signals), with a warning.
  int max_consecutive_crossings = 1000;
  double chatter_interval = 1e-9;  // [s]
};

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

// Sample times for the options: the grid t0, t0+dt, ..., t_end, or the listed times.
// Throws InputError for a non-positive interval or listed times outside [t0, t_end].
std::vector<double> output_times(const SimulationOptions& options);

// Runs the model. Solver failures do not throw: the result keeps the rows up to the
// failure and says why; bad options throw InputError.
SimulationResult simulate(CompiledModel& model, const SimulationOptions& options);

}  // namespace blocksim
