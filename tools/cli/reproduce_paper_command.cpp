// blocksim reproduce-paper: the paper's Table 2 (E2) and Table 3 (E3) from the
// shipped diagrams, in parallel; with --out-dir also every CSV and Figs. 4-12.
// --gains paper|tuned|both: the Table 1 gains, the tuned ones of
// diagrams/tuned_gains_{cascade,pid}.xml, or both side by side.
// --model canonical|calibrated|both: MODEL.md's parameters, the calibrated ones of
// diagrams/calibrated_model.xml (tools/paper/calibrate_model.sh), or both beside
// the paper's own Table 2.
#include <iostream>

#include "framework/error.h"
#include "framework/io/output_files.h"
#include "tools/cli/commands.h"
#include "tools/cli/installed_paths.h"
#include "tools/cli/paper_report.h"
#include "tools/cli/run_support.h"
#include "tools/paper/paper_experiments.h"

namespace blocksim::cli {

namespace {
struct PaperArgs {
  std::string out_dir, json, report, diagrams = shipped_diagram_dir(), gains = "paper", model = "canonical";
  int jobs = 0;
  bool quiet = false;
};

// The studies asked for, labelled: one, or two side by side (--gains both or
// --model both, which may not be combined).
std::vector<std::pair<std::string, paper::Study>> run_studies(const PaperArgs& a, paper::Options o) {
  if (a.gains == "both" && a.model == "both")
    throw InputError("--gains both and --model both cannot be combined: compare one thing at a time");
  if (a.model == "calibrated") paper::use_calibrated_model(o);
  if (a.gains == "tuned") paper::use_tuned_gains(o);
  std::vector<std::pair<std::string, paper::Study>> studies;
  if (a.model == "both") {
    studies.emplace_back("canonical", paper::run_study(o));
    paper::use_calibrated_model(o);
    studies.emplace_back("calibrated", paper::run_study(o));
  } else if (a.gains == "both") {
    studies.emplace_back("paper", paper::run_study(o));
    paper::use_tuned_gains(o);
    studies.emplace_back("tuned", paper::run_study(o));
  } else {
    studies.emplace_back(a.model == "calibrated" ? "calibrated" : a.gains, paper::run_study(o));
  }
  return studies;
}

// --gains both / --model both: the two studies side by side; the CSVs and figures of
// the second go to OUT_DIR/tuned/ or OUT_DIR/calibrated/.
int reproduce(const PaperArgs& a) {
  std::ostream& out = report_stream(a.quiet);
  paper::Options o;
  o.diagram_dir = a.diagrams;
  o.jobs = a.jobs;
  o.with_figure_runs = !a.out_dir.empty();
  std::vector<std::pair<std::string, paper::Study>> studies = run_studies(a, o);
  if (studies.size() == 2) {
    paper::print_comparison(out, {{studies[0].first, &studies[0].second}, {studies[1].first, &studies[1].second}},
                            a.model == "both");
  } else {
    if (a.gains == "tuned") out << "Gains: tuned (" << a.diagrams << "/tuned_gains_{cascade,pid}.xml)\n";
    if (a.model == "calibrated") out << "Model: calibrated (" << a.diagrams << "/calibrated_model.xml)\n";
    if (a.gains == "tuned" || a.model == "calibrated") out << "\n";
    paper::print_tables(out, studies[0].second);
  }
  size_t runs = 0;
  double wall = 0;
  for (const auto& [name, s] : studies) {
    runs += s.runs.size();
    wall += s.wall_seconds;
  }
  out << "\n" << runs << " runs in " << wall << " s wall\n";
  if (!a.report.empty()) {
    AtomicFile file(a.report);
    write_html_report(file.stream(), paper_report(studies));
    file.commit();
  }
  if (!a.json.empty()) {
    nlohmann::json j;
    if (studies.size() == 2) {
      for (const auto& [name, s] : studies) j[name] = paper::tables_json(s);
    } else {
      j = paper::tables_json(studies[0].second);
      j["gains"] = a.gains;
      j["model"] = a.model;
    }
    AtomicFile file(a.json);
    file.stream() << j.dump(2) << "\n";
    file.commit();
  }
  if (!a.out_dir.empty()) {
    for (size_t i = 0; i < studies.size(); ++i) {
      const auto& [name, s] = studies[i];
      std::string dir = i == 1 ? a.out_dir + "/" + name : a.out_dir;
      auto figures = paper::write_outputs(s, dir);
      out << "CSVs in " << dir << "/csv/, " << figures.size() << " figures (" << name << "):\n";
      for (const auto& f : figures) out << "  " << f << "\n";
    }
  }
  return 0;
}
}  // namespace

Action add_reproduce_paper_command(CLI::App& app) {
  auto args = std::make_shared<PaperArgs>();
  CLI::App* sub = app.add_subcommand("reproduce-paper", "run the paper's E2/E3 studies and print Tables 2 and 3");
  sub->add_option("--out-dir", args->out_dir, "also write every run's CSV and the figures (Figs. 4-12) here");
  sub->add_option("--json", args->json, "write the tables as JSON");
  sub->add_option("--report", args->report, "the whole study as one HTML page: tables, drawings, plots of every run");
  sub->add_option("--jobs,-j", args->jobs, "parallel runs (default: one per core)")->check(CLI::NonNegativeNumber);
  sub->add_option("--gains", args->gains,
                  "paper (Table 1, default) | tuned (diagrams/tuned_gains_*.xml) | both, side by side")
      ->check(CLI::IsMember({"paper", "tuned", "both"}));
  sub->add_option("--model", args->model,
                  "canonical (MODEL.md, default) | calibrated (diagrams/calibrated_model.xml) | both, beside the paper's")
      ->check(CLI::IsMember({"canonical", "calibrated", "both"}));
  sub->add_option("--diagrams", args->diagrams, "directory of the shipped diagrams")->check(CLI::ExistingDirectory);
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  return [args]() { return reproduce(*args); };
}

}  // namespace blocksim::cli
