// The nine figures of `reproduce-paper --out-dir`, mirroring the paper's Figs. 4-12,
// drawn by gnuplot from the CSVs of the runs.
#include <filesystem>

#include "framework/io/output_files.h"
#include "framework/io/plot.h"
#include "tools/paper/paper_experiments.h"

namespace blocksim::paper {

namespace fs = std::filesystem;

namespace {

struct Figure {
  std::string file;
  std::string title;
  std::vector<PlotPanel> panels;
};

// One colour per controller in every figure (Okabe-Ito, readable with colour-blindness),
// the reference in black.
const char* const kReference = "black";
const char* const kCascade = "#0072b2";
const char* const kPid = "#d55e00";

PlotSeries series(const fs::path& csv, const std::string& column, const std::string& label,
                  const std::string& colour = "") {
  return PlotSeries{column, label, csv, colour};
}

}  // namespace

std::vector<std::string> write_outputs(const Study& study, const std::string& dir) {
  const fs::path csv_dir = fs::path(dir) / "csv";
  fs::create_directories(csv_dir);
  for (const auto& run : study.runs) write_csv((csv_dir / (run.name + ".csv")).string(), run.outcome.result);
  auto csv = [&](const std::string& name) { return csv_dir / (name + ".csv"); };
  auto has = [&](const std::string& name) {
    for (const auto& r : study.runs)
      if (r.name == name) return true;
    return false;
  };
  if (!has("e1a_open_loop_step")) return {};

  const fs::path e1a = csv("e1a_open_loop_step"), e1b = csv("e1b_open_loop_sine");
  const fs::path e2c = csv("e2_cascade_ML2.5"), e2p = csv("e2_pid_ML2.5");
  const fs::path e3c = csv("e3_cascade_ML2.5_f0.5"), e3p = csv("e3_pid_ML2.5_f0.5");
  const fs::path e4c = csv("e4_cascade"), e4p = csv("e4_pid");
  auto open_loop_pair = [&](const std::vector<std::string>& columns, const std::string& what) {
    std::vector<PlotPanel> panels(2);
    for (const auto& c : columns) {
      panels[0].series.push_back(series(e1a, c, c));
      panels[1].series.push_back(series(e1b, c, c));
    }
    panels[0].y_label = "(a) step input E1a: " + what;
    panels[1].y_label = "(b) sine input E1b: " + what;
    return panels;
  };

  std::vector<Figure> figures;
  figures.push_back({"fig04_spool_displacement.png", "Fig. 4: spool displacement", open_loop_pair({"X"}, "X [m]")});
  figures.push_back({"fig05_position.png", "Fig. 5: piston position", open_loop_pair({"x"}, "x [m]")});
  figures.push_back({"fig06_speed.png", "Fig. 6: piston speed", open_loop_pair({"v"}, "v [m/s]")});
  figures.push_back({"fig07_pressures.png", "Fig. 7: chamber pressures (absolute)",
                     open_loop_pair({"PA", "PB"}, "PA, PB [Pa]")});
  figures.push_back({"fig08_mass_flow.png", "Fig. 8: net mass flow into the chambers",
                     open_loop_pair({"mA", "mB"}, "mA, mB [kg/s]")});
  figures.push_back({"fig09_step_pid_vs_cascade.png", "Fig. 9: step response, ML = 2.5 kg: cascade vs classical PID",
                     {{{series(e2c, "x_ref", "x_ref", kReference), series(e2c, "x", "x cascade", kCascade),
                        series(e2p, "x", "x PID", kPid)},
                       "x [m]",
                       std::pair<double, double>{0, 10}},
                      {{series(e2c, "u", "u cascade", kCascade), series(e2p, "u", "u PID", kPid)}, "u [V]", std::pair<double, double>{0, 10}}}});
  figures.push_back({"fig10_tracking_pid.png", "Fig. 10: tracking 0.5 Hz, ML = 2.5 kg, classical PID",
                     {{{series(e3p, "x_ref", "x_ref", kReference), series(e3p, "x", "x", kPid)}, "x [m]", std::nullopt},
                      {{series(e3p, "e", "e", kPid)}, "e [m]", std::nullopt}}});
  figures.push_back({"fig11_tracking_cascade.png", "Fig. 11: tracking 0.5 Hz, ML = 2.5 kg, cascade",
                     {{{series(e3c, "x_ref", "x_ref", kReference), series(e3c, "x", "x", kCascade)}, "x [m]", std::nullopt},
                      {{series(e3c, "e", "e", kCascade)}, "e [m]", std::nullopt}}});
  figures.push_back({"fig12_varying_frequency.png",
                     "Fig. 12: varying frequency 0.2 / 1 / 0.5 Hz, ML = 2.5 kg: (a) cascade, (b) classical PID",
                     {{{series(e4c, "x_ref", "x_ref", kReference), series(e4c, "x", "x cascade", kCascade)}, "(a) x [m]",
                       std::nullopt},
                      {{series(e4p, "x_ref", "x_ref", kReference), series(e4p, "x", "x PID", kPid)}, "(b) x [m]",
                       std::nullopt},
                      {{series(e4c, "e", "e cascade", kCascade), series(e4p, "e", "e PID", kPid)}, "e [m]",
                       std::nullopt}}});

  std::vector<std::string> written;
  for (const auto& f : figures) {
    PlotSpec spec;
    spec.csv = f.panels.front().series.front().csv;
    spec.png = fs::path(dir) / f.file;
    spec.title = f.title;
    spec.panels = f.panels;
    plot_csv(spec);
    written.push_back(spec.png.string());
  }
  return written;
}

}  // namespace blocksim::paper
