// What `fit` and `tune` share on the command line, registered once: the diagram and
// its overrides, the parameters varied and the experiments, the global stage's
// budget and seed, the parallel runs, the simulation settings and the outputs; and
// the outputs claimed before the search (framework/io/output_files.h: a search that
// fails leaves no file), committed together after it.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "framework/io/output_files.h"
#include "framework/studies/runner.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

struct StudyArgs {
  DiagramArgs input;
  std::vector<std::string> vary, experiments;
  int global_evals = 0, jobs = 0;
  unsigned long seed = 1;
  SimulationOverrides sim;
  std::string output_times;
  std::string out, json;
  bool quiet = false;
  // The simulation overrides of every run: --output-times parsed, no progress line.
  SimulationOverrides run_overrides() const;
};

// The help texts that differ between the commands.
struct StudyHelp {
  std::string vary, experiment, global_evals, jobs, out, quiet;
};

// DIAGRAM, --params, --set, --vary, --experiment.
void add_study_inputs(CLI::App& app, StudyArgs& a, const StudyHelp& help);
// --global-evals, --seed, --jobs.
void add_study_search(CLI::App& app, StudyArgs& a, const StudyHelp& help);
// The simulation options, --out, --json, --quiet.
void add_study_outputs(CLI::App& app, StudyArgs& a, const StudyHelp& help);

// --out (the parameter file) and --json claimed; null where not asked for.
struct StudyOutputs {
  explicit StudyOutputs(const StudyArgs& a);
  OutputSet files;
  AtomicFile* parameters = nullptr;
  AtomicFile* json = nullptr;
};

}  // namespace blocksim::cli
