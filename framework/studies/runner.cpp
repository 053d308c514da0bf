#include "framework/studies/runner.h"

#include <chrono>

#include "framework/simulation/simulator.h"

namespace blocksim {

void SimulationOverrides::apply(SimulationOptions& o) const {
  if (t_end) o.t_end = *t_end;
  if (rtol) o.solver.rtol = *rtol;
  if (atol) o.solver.atol = *atol;
  if (output_interval) o.output_interval = *output_interval;
  if (max_step) o.solver.max_step = *max_step;
  if (fixed_step) o.solver.fixed_step = *fixed_step;
  if (solver) o.solver.method = *solver;
  if (linear_solver) o.solver.linear_solver = *linear_solver;
  if (jacobian) o.solver.jacobian = *jacobian;
  if (output_times) o.output_times = *output_times;
  o.progress = progress;
  if (no_zero_crossing) o.zero_crossing = false;
  if (max_consecutive_crossings) o.max_consecutive_crossings = *max_consecutive_crossings;
  if (!initial_values.empty()) o.initial_values = initial_values;
}

LoadedRun load_run(const RunRequest& request) {
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  LoadedDiagram loaded = request.text.empty() ? load_diagram(request.diagram, request.load)
                                               : load_diagram_text(request.text, request.diagram, request.load);
  LoadedRun run;
  RunOutcome& out = run.outcome;
  out.diagram_name = loaded.diagram.name();
  out.file = loaded.file;
  out.parameters = std::move(loaded.parameters);
  out.options = loaded.simulation;
  request.simulation.apply(out.options);
  run.model = compile(std::move(loaded.diagram));
  out.load_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  out.num_blocks = run.model->num_blocks();
  out.num_states = run.model->num_states();
  for (const AlgebraicLoop& loop : run.model->algebraic_loops()) out.algebraic_loops.push_back(loop.describe());
  out.units.push_back("s");
  for (const auto& u : run.model->log_units()) out.units.push_back(u);
  return run;
}

void simulate_run(LoadedRun& run, const std::vector<RowSink*>& sinks) {
  run.outcome.result = sinks.empty() ? simulate(*run.model, run.outcome.options)
                                     : simulate(*run.model, run.outcome.options, sinks);
  run.outcome.interrupted = run.outcome.result.interrupted;
  if (run.outcome.interrupted) run.outcome.interrupted_phase = "solve";
}

RunOutcome run_diagram(const RunRequest& request) {
  LoadedRun run = load_run(request);
  if (request.on_start) {
    std::vector<std::string> columns{"time"};
    for (const auto& c : run.model->log_columns()) columns.push_back(c);
    request.on_start(columns, run.outcome.units);
  }
  if (!request.on_row) {
    simulate_run(run, {});
    return std::move(run.outcome);
  }
  Simulator simulator(*run.model, run.outcome.options);  // the rows kept, and each handed to on_row
  simulator.observe_rows(request.on_row);
  run.outcome.result = simulator.run();
  run.outcome.stopped = simulator.stopped();
  run.outcome.interrupted = run.outcome.result.interrupted;
  if (run.outcome.interrupted) run.outcome.interrupted_phase = "solve";
  return std::move(run.outcome);
}

}  // namespace blocksim
