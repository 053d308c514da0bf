#include "tools/cli/study_options.h"

#include "tools/cli/run_support.h"

namespace blocksim::cli {

SimulationOverrides StudyArgs::run_overrides() const {
  SimulationOverrides overrides = sim;
  if (!output_times.empty()) overrides.output_times = parse_number_list(output_times, "--output-times");
  overrides.progress = false;
  return overrides;
}

void add_study_inputs(CLI::App& app, StudyArgs& a, const StudyHelp& help) {
  add_diagram_options(app, a.input, " in every experiment");
  app.add_option("--vary", a.vary, help.vary);
  app.add_option("--experiment", a.experiments, help.experiment);
}

void add_study_search(CLI::App& app, StudyArgs& a, const StudyHelp& help) {
  app.add_option("--global-evals", a.global_evals, help.global_evals)->check(CLI::NonNegativeNumber);
  app.add_option("--seed", a.seed, "seed of the randomised global method (crs2)");
  app.add_option("--jobs,-j", a.jobs, help.jobs)->check(CLI::Range(0, 1024));
}

void add_study_outputs(CLI::App& app, StudyArgs& a, const StudyHelp& help) {
  add_simulation_options(app, a.sim, a.output_times);
  app.add_option("--out", a.out, help.out);
  app.add_option("--json", a.json, "write the result as JSON");
  app.add_flag("--quiet,-q", a.quiet, help.quiet);
}

StudyOutputs::StudyOutputs(const StudyArgs& a) {
  if (!a.out.empty()) parameters = &files.add(a.out);
  if (!a.json.empty()) json = &files.add(a.json);
}

}  // namespace blocksim::cli
