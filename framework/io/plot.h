// PNG plots of a logged CSV (first column `time`) drawn by gnuplot (pngcairo).
//
// We write a gnuplot script to a temporary file and run `gnuplot SCRIPT` as a child
// process (posix_spawn, no shell), so no file name or label is ever parsed by a
// shell. Columns are referenced by index, after we read the CSV header ourselves:
// an unknown column is reported before gnuplot runs, and odd column names never
// reach gnuplot's own column-name lookup. The PNG is drawn under a temporary name
// beside the target and renamed on success (DESIGN.md: no half-written outputs).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace blocksim {

// One curve: a CSV column and its legend text (the column name when empty), from
// the spec's CSV or, to compare runs in one panel, from a CSV of its own.
struct PlotSeries {
  std::string column;
  std::string label;
  std::filesystem::path csv;  // empty: PlotSpec::csv
  // gnuplot colour ("#0072b2", "black"): the same thing in the same colour across
  // panels and figures. Empty: the next of gnuplot's cycle within the panel.
  std::string colour = {};
};

// One stacked panel: its curves share the y axis.
struct PlotPanel {
  std::vector<PlotSeries> series;
  std::string y_label;                               // e.g. "x, x_ref [m]"
  std::optional<std::pair<double, double>> x_range;  // [s]; whole record when empty
};

struct PlotSpec {
  std::filesystem::path csv;
  std::filesystem::path png;
  std::string title;
  std::vector<PlotPanel> panels;  // drawn top to bottom
  int width = 1000;               // [px]
  int panel_height = 300;         // [px] per panel
  std::string gnuplot = "gnuplot";  // program, looked up on PATH unless it has a '/'
  // The x axis: the CSVs' first column (a Bode plot's is frequency), its label, and
  // a logarithmic scale.
  std::string x_column = "time";
  std::string x_label = "time [s]";
  bool log_x = false;
};

// Draws spec.png from spec.csv.
// Throws std::invalid_argument for a bad spec (no panels, empty panel, unknown
// column, inverted x range, a CSV whose first column is not `x_column`) before
// gnuplot runs; IoError for an unreadable CSV, and when gnuplot is missing or fails,
// with gnuplot's stderr in the message. spec.png is untouched on failure.
void plot_csv(const PlotSpec& spec);

// One panel per distinct unit, in order of first appearance; each panel's y label
// is "name1, name2 [unit]" (an empty unit is written "-"), legends are the column
// names, the x axis is "time [s]". columns and units are parallel; a `time`
// column in `columns` is skipped. Throws std::invalid_argument when the lengths
// differ or no signal is left.
PlotSpec default_plot(const std::filesystem::path& csv_path,
                      const std::filesystem::path& png_path, const std::string& title,
                      const std::vector<std::string>& columns,
                      const std::vector<std::string>& units);

// Column names of a CSV's header line (trimmed, surrounding quotes removed).
// Throws IoError when the file cannot be read or is empty.
std::vector<std::string> read_csv_header(const std::filesystem::path& csv_path);

}  // namespace blocksim
