// blocksim as a library: the one header a program that embeds the simulator needs.
// Load a diagram from a file or a string, override parameters, choose solver options,
// run, and read the result as named columns, statistics, events, metrics and the
// failure if any. Errors in the input throw blocksim::InputError with the messages
// `blocksim run` prints ("FILE:LINE: error: ..."); a solver failure does not throw
// (the result keeps the rows computed before it, as the CLI's CSV does).
//
//   #include "framework/embed/blocksim.h"
//   #include <iostream>
//
//   int main() try {
//     auto sim = blocksim::embed::Simulation::from_file("diagrams/closed_loop_pid.xml");
//     sim.set("Kp", "2.5");                    // as --set Kp=2.5
//     sim.options().t_end = 1.0;               // as --t-end 1
//     sim.options().solver = "cvode-bdf";      // every `blocksim run` solver option
//     blocksim::embed::Result result = sim.run();
//     if (result.failure()) {
//       std::cerr << "failed at t = " << result.failure()->time << ": " << result.failure()->message << "\n";
//       return 3;
//     }
//     const std::vector<double>& x = result.column("x");
//     std::cout << "x(t_end) = " << x.back() << " after " << result.statistic("steps") << " steps\n";
//     for (const auto& [name, value] : result.metrics("step", "x", "x_ref"))
//       std::cout << name << " = " << (value ? *value : 0.0) << "\n";
//   } catch (const blocksim::InputError& e) {
//     std::cerr << e.what() << "\n";         // "closed_loop_pid.xml:12: error: ..."
//     return 2;
//   }
//
// A diagram's <plugin file="..."/> loads its block libraries; load_block_library and
// load_block_libraries_from_search_path do what --plugin and BLOCKSIM_PLUGIN_PATH do
// for the command.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/error.h"
#include "framework/simulation/result.h"
#include "framework/embed/studies.h"
#include "framework/studies/runner.h"

namespace blocksim::embed {

// The solver options of `blocksim run` (--t-end, --solver, --rtol, ...), each unset
// one taken from the diagram's <simulation>.
using SolverOptions = SimulationOverrides;

struct Failure {
  double time = 0;  // [s]
  std::string message;
};

class Result {
 public:
  explicit Result(RunOutcome outcome);

  // "time", then every logged signal, in the diagram's order (the CSV's header).
  const std::vector<std::string>& column_names() const { return outcome_.result.columns; }
  // One column; InputError naming the columns there are when absent.
  const std::vector<double>& column(const std::string& name) const;
  const std::string& unit(const std::string& column) const;  // "s" for time
  size_t rows() const { return outcome_.result.rows(); }

  // Solver and event statistics by name (`blocksim run --json`'s "solver" and
  // "events" numbers): steps, rhs_evals, jac_evals, error_test_failures,
  // nonlinear_failures, restarts, root_evals, crossings, sample_hits, mode_repairs,
  // load_s, solve_s, jac_s.
  const std::map<std::string, double>& statistics() const { return statistics_; }
  double statistic(const std::string& name) const;  // InputError for an unknown name
  // The located zero crossings, in time order (`blocksim run --events`).
  const std::vector<ZeroCrossingEvent>& events() const { return outcome_.result.events; }
  const std::vector<std::string>& warnings() const { return outcome_.result.warnings; }

  // `--metrics step` (rise, settling and peak time, overshoot, steady-state error of
  // `signal` towards the final value of `reference`) or `--metrics tracking` (RMSE,
  // ISE, IAE, ITAE of reference - signal), every time from the reference's step; an
  // empty name is found as `run --metrics` finds it (resolve_metric_columns); nullopt
  // where a metric is undefined (a step that never reaches 90 %). InputError for
  // another kind or an absent column.
  std::map<std::string, std::optional<double>> metrics(const std::string& kind, const std::string& signal,
                                                       const std::string& reference) const;

  const std::optional<Failure>& failure() const { return failure_; }
  // Everything the run produced (parameters as evaluated, the options used, ...).
  const RunOutcome& outcome() const { return outcome_; }

 private:
  RunOutcome outcome_;
  std::map<std::string, std::vector<double>> columns_;
  std::map<std::string, double> statistics_;
  std::optional<Failure> failure_;
};

class Simulation {
 public:
  // The diagram is read by run(), so every error (file, parameters) surfaces there
  // with its FILE:LINE.
  static Simulation from_file(std::string path);
  // `name` stands for the file in messages and anchors relative <include> and <plugin>.
  static Simulation from_string(std::string xml, std::string name = "diagram.xml");

  // A parameter override, as --set NAME=VALUE (PATH/NAME for a subsystem's).
  Simulation& set(const std::string& name, const std::string& value);
  Simulation& set(const std::string& name, double value);
  SolverOptions& options() { return options_; }

  Result run() const;

  // Every parameter of the diagram (its own, scope "", then each subsystem
  // instance's) with the overrides applied: name, scope, value, text, unit, doc.
  std::vector<ParameterRecord> parameters() const;
  // `blocksim sweep`: the spec's grid and samples over this simulation (its overrides
  // below each run's, its options in every run; the spec's own simulation settings
  // are replaced). InputError for a parameter the diagram lacks, a metric column it
  // does not log, or a simulation made from a string. A failing run is a row.
  SweepTable sweep(SweepSpec spec) const;
  // `blocksim tune`: minimises the objective over the varied parameters. InputError
  // for bad names, bounds or objectives; a result with !feasible when every run failed.
  TuneOutcome tune(const TuneRequest& request) const;

 private:
  Simulation() = default;
  std::shared_ptr<const DiagramTemplate> load_template(const std::string& what) const;
  std::string path_;
  std::optional<std::string> xml_;
  std::vector<std::pair<std::string, std::string>> overrides_;
  SolverOptions options_;
};

// A block library built with blocksim_add_block_library (as `--plugin FILE`).
void load_block_library(const std::string& file);
// Every library in the BLOCKSIM_PLUGIN_PATH directories (as the command does).
void load_block_libraries_from_search_path();

}  // namespace blocksim::embed
