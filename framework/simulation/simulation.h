// simulate(): one run of a compiled model, start to end. The loop itself, its
// segments, events and the order of an instant's steps, is the Simulator
// (framework/simulation/simulator.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/simulation/options.h"
#include "framework/simulation/result.h"
#include "framework/simulation/row_sink.h"
#include "framework/solvers/solver.h"

namespace blocksim {

// Simulator(model, options).run(). Solver failures do not throw: the result keeps
// the rows up to the failure and says why; bad options throw InputError.
SimulationResult simulate(CompiledModel& model, const SimulationOptions& options);
// The same run with its rows streamed to `sinks` (framework/simulation/row_sink.h)
// instead of kept: the result's values stay empty, streamed_rows counts them.
SimulationResult simulate(CompiledModel& model, const SimulationOptions& options, const std::vector<RowSink*>& sinks);

}  // namespace blocksim
