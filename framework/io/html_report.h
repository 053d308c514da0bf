// One self-contained HTML page for one run or a whole study: per run, the diagram's
// drawing (inline SVG), interactive plots of every logged signal, then tables
// (parameters with units and where they were set, solver statistics, events, metrics)
// (uPlot, framework/io/report_assets.h: drag to zoom, wheel to zoom, shift+wheel or
// the arrow keys to pan, double-click to reset, values under the cursor in the
// legend). Nothing is loaded from the network: the script and style are inline.
//
// The data of a run sits in <script type="application/json" class="signal-data">
// blocks: one for the time (data-signal="time") and one per logged signal, each
// {"name", "unit", "rows", "source_rows", "values": [...]}. A long record is reduced
// to its min/max envelope over kPlotColumns columns (framework/io/plot_envelope.h)
// before it is embedded; source_rows says how many rows the run had.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "framework/simulation/result.h"

namespace blocksim {

inline constexpr size_t kPlotColumns = 1500;  // pixel columns the envelope keeps

struct ReportTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as header
};

struct ReportRun {
  std::string heading;      // "closed_loop_cascade" or "E2: cascade, ML = 5 kg"
  std::string source;       // the diagram file
  std::string drawing_svg;  // Graphviz's SVG; empty: none
  std::vector<ReportTable> tables;
  const SimulationResult* result = nullptr;  // the logged signals; null: no plots
  std::vector<std::string> units;            // per result column ("s" for time)
};

struct HtmlReport {
  std::string title;
  std::vector<ReportTable> tables;  // study-wide tables, before the runs
  std::vector<ReportRun> runs;
};

// IoError (exit 4) when the plotting library was not built in (tools/bootstrap
// installs it); std::invalid_argument for a table row of the wrong length or units
// that do not match the columns.
void write_html_report(std::ostream& out, const HtmlReport& report);

}  // namespace blocksim
