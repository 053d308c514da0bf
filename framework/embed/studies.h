// Studies through the embedding API: the sweep and the tuning `blocksim sweep` and
// `blocksim tune` run (framework/studies has the engines), described by values rather
// than command-line texts. Simulation::sweep and Simulation::tune (blocksim.h) run them
// on the simulation's diagram, its overrides as the base of every run and its solver
// options in every run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/studies/objective.h"
#include "framework/studies/sweep.h"
#include "framework/studies/tuner.h"

namespace blocksim::embed {

// What a sweep gave: one row per planned run, in plan order whatever the number of
// threads, with the columns of `blocksim sweep --out` (sweep_columns).
struct SweepTable {
  SweepSpec spec;
  std::vector<std::string> columns;
  std::vector<SweepRow> rows;
  int threads = 1;
  double wall_seconds = 0;
};

// One experiment of a tuning objective (as --experiment): overrides over the
// simulation's, and optionally another diagram, objective, error column, weight or
// end time than the request's.
struct TuneExperiment {
  Overrides overrides;
  std::optional<std::string> diagram, objective, error;
  std::optional<double> weight, t_end;
};

struct TuneRequest {
  struct Vary {
    std::string name;
    double lower = 0, upper = 1;
    std::optional<double> start;  // unset: the diagram's value, clamped to the bounds
  };
  std::vector<Vary> vary;
  std::string objective = "itae";  // ise | iae | itae | rmse | step-spec
  ObjectiveSpec columns;           // error, signal, reference and step-spec limits
  std::vector<TuneExperiment> experiments;  // empty: the diagram as it is
  Combine combine = Combine::Sum;
  TunerOptions tuner;
  int jobs = 0;  // experiments of one evaluation in parallel; 0: one per core
};

struct TuneOutcome {
  std::vector<std::string> names;   // the varied parameters, in request order
  std::vector<std::string> labels;  // per experiment, "diagram(ML=5)"
  TuneResult result;
  Score start, best;                // per-experiment scores at the start and the best point
};

}  // namespace blocksim::embed
