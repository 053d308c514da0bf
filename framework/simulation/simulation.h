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

#include "framework/model/compiled_model.h"
#include "framework/simulation/options.h"
#include "framework/simulation/result.h"
#include "framework/solvers/solver.h"

namespace blocksim {

// Runs the model. Solver failures do not throw: the result keeps the rows up to the
// failure and says why; bad options throw InputError.
SimulationResult simulate(CompiledModel& model, const SimulationOptions& options);

}  // namespace blocksim
