// blocksim reproduce-paper: the paper's Table 2 (E2) and Table 3 (E3) from the
// shipped diagrams, in parallel; with --out-dir also every CSV and Figs. 4-12.
#include <iostream>

#include "framework/output_files.h"
#include "tools/cli/commands.h"
#include "tools/paper/paper_experiments.h"

namespace blocksim::cli {

namespace {
struct PaperArgs {
  std::string out_dir, json, diagrams = BLOCKSIM_DIAGRAM_DIR;
  int jobs = 0;
};

int reproduce(const PaperArgs& a) {
  paper::Options o;
  o.diagram_dir = a.diagrams;
  o.jobs = a.jobs;
  o.with_figure_runs = !a.out_dir.empty();
  paper::Study study = paper::run_study(o);
  paper::print_tables(std::cout, study);
  std::cout << "\n" << study.runs.size() << " runs in " << study.wall_seconds << " s wall\n";
  if (!a.json.empty()) {
    AtomicFile file(a.json);
    file.stream() << paper::tables_json(study).dump(2) << "\n";
    file.commit();
  }
  if (!a.out_dir.empty()) {
    auto figures = paper::write_outputs(study, a.out_dir);
    std::cout << "CSVs in " << a.out_dir << "/csv/, " << figures.size() << " figures:\n";
    for (const auto& f : figures) std::cout << "  " << f << "\n";
  }
  return 0;
}
}  // namespace

Action add_reproduce_paper_command(CLI::App& app) {
  auto args = std::make_shared<PaperArgs>();
  CLI::App* sub = app.add_subcommand("reproduce-paper", "run the paper's E2/E3 studies and print Tables 2 and 3");
  sub->add_option("--out-dir", args->out_dir, "also write every run's CSV and the figures (Figs. 4-12) here");
  sub->add_option("--json", args->json, "write the tables as JSON");
  sub->add_option("--jobs,-j", args->jobs, "parallel runs (default: one per core)")->check(CLI::NonNegativeNumber);
  sub->add_option("--diagrams", args->diagrams, "directory of the shipped diagrams")->check(CLI::ExistingDirectory);
  return [args]() { return reproduce(*args); };
}

}  // namespace blocksim::cli
