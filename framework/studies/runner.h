// Load, compile and simulate one diagram file: what `blocksim run`, `reproduce-paper`
// and the tests share. Bad input throws InputError; a solver failure does not throw
// (the result says so and keeps the rows computed up to it).
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"

namespace blocksim {

// Command-line settings that take precedence over the diagram's <simulation>.
struct SimulationOverrides {
  std::optional<double> t_end, rtol, atol, output_interval, max_step, fixed_step;
  std::optional<SolverMethod> solver;
  std::optional<LinearSolverKind> linear_solver;
  std::optional<JacobianKind> jacobian;
  std::optional<std::vector<double>> output_times;
  bool progress = false;
  bool no_zero_crossing = false;  // --no-zero-crossing
  std::optional<int> max_consecutive_crossings;
  std::vector<StateValue> initial_values;  // --initial FILE: states by name

  void apply(SimulationOptions& options) const;
};

struct RunRequest {
  std::string diagram;  // path (with `text`: the name it goes by, anchoring relative files)
  std::string text;     // the diagram's XML, when it comes from a string rather than the file
  LoadOptions load;
  SimulationOverrides simulation;
  // Called once the model is compiled, before the solver starts, with the result's
  // column names and units ("time" and "s" first): a stream of the rows (on_row)
  // announces its columns with them.
  std::function<void(const std::vector<std::string>& columns, const std::vector<std::string>& units)> on_start;
  // Simulator::observe_rows: each row as it is recorded; false stops the run there.
  std::function<bool(std::span<const double> row)> on_row;
};

struct RunOutcome {
  std::string diagram_name;
  std::string file;
  std::vector<ParameterRecord> parameters;
  SimulationOptions options;  // as used
  std::vector<std::string> units;  // per result column ("s" for time)
  SimulationResult result;
  double load_seconds = 0;  // parse, flatten and compile
  double write_seconds = 0;  // finishing the output files (blocksim run times it; 0 elsewhere)
  double plot_seconds = 0;   // drawing the plot (blocksim run --plot)
  // A signal that stopped the command (the solve: result.interrupted; or later) and
  // the phase it came in: "solve", "write" or "plot".
  int interrupted = 0;
  std::string interrupted_phase;
  int num_blocks = 0;
  int num_states = 0;
  std::vector<std::string> algebraic_loops;  // AlgebraicLoop::describe() of each, for the summary
  bool stopped = false;  // on_row asked to stop; the result's rows end there
};

RunOutcome run_diagram(const RunRequest& request);

// run_diagram in two steps, for a caller that streams the rows (blocksim run): the
// diagram loaded and compiled (the outcome filled but for its result), then run
// with its rows going to `sinks` (framework/simulation/row_sink.h).
struct LoadedRun {
  RunOutcome outcome;
  std::unique_ptr<CompiledModel> model;
};
LoadedRun load_run(const RunRequest& request);
void simulate_run(LoadedRun& run, const std::vector<RowSink*>& sinks);

}  // namespace blocksim
