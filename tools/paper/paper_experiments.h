// The reference paper's studies (MODEL.md section 3) run through the shipped
// diagrams: E2 step responses (Table 2), E3 tracking (Table 3), and for the figures
// E1a/E1b open loop and E4 varying frequency. Used by `blocksim reproduce-paper`
// and by the benchmark that times it.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "framework/studies/metrics.h"
#include "framework/studies/runner.h"

namespace blocksim::paper {

inline const std::vector<double> kMasses{2.5, 5.0, 8.0};        // [kg]
inline const std::vector<double> kFrequencies{0.2, 0.5, 1.0};  // [Hz]
inline const std::vector<std::string> kControllers{"cascade", "pid"};

struct Options {
  std::string diagram_dir;  // where closed_loop_*.xml etc. are
  int jobs = 0;             // 0: one per core
  bool with_figure_runs = false;  // also E1a, E1b, E4 (for the figures)
  // Gains for both controllers' position PID (and Kv for the cascade), as
  // --set overrides; empty: the diagrams' defaults (the paper's Table 1).
  std::vector<std::pair<std::string, std::string>> gain_overrides;
  // Then each controller's own (tuned gains differ between them), after gain_overrides.
  std::vector<std::pair<std::string, std::string>> cascade_gain_overrides, pid_gain_overrides;
  // The model's parameters for every run, before the gains (the calibrated model:
  // plant/Fc, ...; a top-level name such as Ki reaches the closed loops only).
  std::vector<std::pair<std::string, std::string>> model_overrides;
};

// The calibrated model shipped with the diagrams (DIR/calibrated_model.xml, written
// by tools/paper/calibrate_model.sh) as Options::model_overrides. Throws InputError
// when it is missing or malformed.
void use_calibrated_model(Options& options);

// The tuned gains shipped with the diagrams (DIR/tuned_gains_cascade.xml and
// DIR/tuned_gains_pid.xml, written by `blocksim tune --out`) as Options overrides.
// Throws InputError when a file is missing or malformed.
void use_tuned_gains(Options& options);

// One run of the study, named for its CSV ("e2_cascade_ML2.5").
struct Run {
  std::string name;
  std::string experiment;  // E1a, E1b, E2, E3, E4
  std::string controller;  // cascade | pid | open
  double ML = 2.5;
  double f = 0;  // E3 only
  RunOutcome outcome;
};

struct StepRow {
  double ML;
  std::string controller;
  metrics::StepMetrics m;
};
struct TrackingRow {
  double ML;
  double f;
  double rmse_cascade_mm;
  double rmse_pid_mm;
};

struct Study {
  std::vector<Run> runs;
  std::vector<StepRow> table2;
  std::vector<TrackingRow> table3;
  double wall_seconds = 0;
};

// Runs everything in parallel; throws InputError when a run cannot start and
// SolverError naming the run when one fails.
Study run_study(const Options& options);

// "2.5", "5", "0.2", "1": the keys of the tables and of the JSON.
std::string key(double v);

void print_tables(std::ostream& out, const Study& study);
// Tables 2 and 3 with the paper's gains and the tuned gains side by side.
void print_comparison(std::ostream& out, const Study& paper_gains, const Study& tuned_gains);
// Tables 2 and 3 of several studies side by side, each row labelled; with_published
// adds the paper's own Table 2 row (published_table2()) above each.
void print_comparison(std::ostream& out, const std::vector<std::pair<std::string, const Study*>>& studies,
                      bool with_published);

// The paper's Table 2, with Table 1's gains: rise time [s], settling time [s],
// overshoot [%], steady-state error [mm].
struct PublishedStepRow {
  double ML;
  std::string controller;
  double rise_time, settling_time, overshoot_percent, ess_mm;
};
const std::vector<PublishedStepRow>& published_table2();
nlohmann::json tables_json(const Study& study);

// Writes every run's CSV to DIR/csv/ and the nine figures (paper Figs. 4-12) to DIR.
// Returns the figure paths.
std::vector<std::string> write_outputs(const Study& study, const std::string& dir);

}  // namespace blocksim::paper
