// An operating point: a time and state values by name (the states not named keep
// the diagram's own initial values), found by trim (trim.h), taken from a
// simulation (snapshot below) or read from an operating-point file (the parameter
// file format with <state> entries, framework/io/parameter_file.h).
#pragma once

#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/simulation/options.h"
#include "framework/simulation/state_values.h"

namespace blocksim::analysis {

struct OperatingPoint {
  double time = 0;
  std::vector<StateValue> states;
};

// The model's full state vector at `op`: its initial states at op.time (modes and
// discrete states reset, initialize hooks run), then op's values by name.
// InputError for a state the model does not have.
std::vector<double> state_vector(CompiledModel& model, const OperatingPoint& op);

// Every state of the model at (t, x), by name.
OperatingPoint operating_point_of(const CompiledModel& model, double t, const std::vector<double>& x);

// The state reached by simulating from `options.t0` (with `options.initial_values`) to
// `t`: the model's ODE integrated by options' solver segment by segment between the
// sources' discontinuities. Zero crossings are not located and discrete blocks hold
// their first outputs (modes follow their signals), so a snapshot of a hybrid diagram
// approximates the simulation's state. SolverError when the solver fails.
OperatingPoint snapshot(CompiledModel& model, const SimulationOptions& options, double t);

}  // namespace blocksim::analysis
