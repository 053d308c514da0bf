// blocksim bode DIAGRAM --open S | --input S --output S: frequency response over a
// range as CSV and a Bode plot; for a loop transfer the gain and phase margins with
// their crossovers, the closed-loop bandwidth and the sensitivity peak.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "framework/analysis/bode_files.h"
#include "framework/analysis/frequency_response.h"
#include "framework/error.h"
#include "framework/io/output_files.h"
#include "tools/cli/analysis_options.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_support.h"

namespace blocksim::cli {

namespace {

struct BodeArgs {
  AnalysisArgs analysis;
  double f_min = 0.01, f_max = 1000;
  int points = 400;
  std::string out, plot, json;
  bool quiet = false;
};

nlohmann::json crossing_json(const std::optional<analysis::Crossing>& c) {
  if (!c) return nullptr;
  return {{"frequency_hz", c->frequency}, {"margin", c->margin}};
}

nlohmann::json margins_json(const analysis::LoopMargins& l) {
  nlohmann::json gains = nlohmann::json::array(), phases = nlohmann::json::array();
  for (const auto& c : l.gain_crossovers) gains.push_back(crossing_json(c));
  for (const auto& c : l.phase_crossovers) phases.push_back(crossing_json(c));
  return {{"phase_margin_deg", crossing_json(l.phase_margin)},
          {"gain_margin_db", crossing_json(l.gain_margin)},
          {"gain_crossovers", gains},
          {"phase_crossovers", phases},
          {"sensitivity_peak", l.sensitivity_peak},
          {"sensitivity_peak_hz", l.sensitivity_peak_frequency},
          {"closed_loop_bandwidth_hz", l.bandwidth ? nlohmann::json(*l.bandwidth) : nlohmann::json(nullptr)},
          {"closed_loop_stable", l.closed_loop_stable},
          {"closed_loop_marginal", l.closed_loop_marginal}};
}

void print_margins(std::ostream& out, const std::string& pair, const analysis::LoopMargins& l) {
  out << std::setprecision(4) << pair << ":\n";
  if (l.phase_margin)
    out << "  phase margin " << l.phase_margin->margin << " deg at " << l.phase_margin->frequency << " Hz\n";
  else
    out << "  phase margin: none (|L| does not cross 1 in the range)\n";
  if (l.gain_margin)
    out << "  gain margin " << l.gain_margin->margin << " dB at " << l.gain_margin->frequency << " Hz\n";
  else
    out << "  gain margin: infinite (the phase does not cross -180 deg in the range)\n";
  out << "  sensitivity peak Ms " << l.sensitivity_peak << " (" << 20 * std::log10(l.sensitivity_peak) << " dB) at "
      << l.sensitivity_peak_frequency << " Hz\n";
  out << "  closed-loop bandwidth " << (l.bandwidth ? std::to_string(*l.bandwidth) + " Hz" : "above the range")
      << "; closed loop "
      << (l.closed_loop_stable ? "stable" : l.closed_loop_marginal ? "marginally stable (a pole on the imaginary axis)" : "UNSTABLE")
      << "\n";
}

int bode(const BodeArgs& a) {
  if (!(a.f_min > 0) || !(a.f_max > a.f_min)) throw InputError("--f-min and --f-max need 0 < f-min < f-max");
  if (a.points < 2) throw InputError("--points needs at least 2");
  const analysis::LinearModel m = linearize_from(a.analysis);
  const std::vector<double> f = analysis::log_frequencies(a.f_min, a.f_max, a.points);
  std::vector<analysis::BodeCurve> curves;
  nlohmann::json pairs = nlohmann::json::object();
  for (int i = 0; i < static_cast<int>(m.outputs.size()); ++i)
    for (int j = 0; j < static_cast<int>(m.inputs.size()); ++j) curves.push_back(analysis::bode(m, i, j, f));
  std::vector<analysis::LoopMargins> margins;
  for (const auto& c : curves) {
    nlohmann::json entry;
    if (m.loop_transfer) {
      margins.push_back(analysis::loop_margins(m, c.output, c.input, f));
      entry = margins_json(margins.back());
    } else {
      auto bw = analysis::bandwidth(m, c.output, c.input, f);
      entry = {{"bandwidth_hz", bw ? nlohmann::json(*bw) : nlohmann::json(nullptr)}};
    }
    pairs[analysis::pair_name(m, c)] = entry;
  }
  const std::string csv = a.out.empty() ? default_output_path(a.analysis.diagram, "_bode.csv") : a.out;
  analysis::write_bode_csv(csv, m, curves);
  // gnuplot missing or failing is an IoError: exit 4 (tools/cli/exit_codes.h).
  if (!a.plot.empty()) analysis::plot_bode(csv, a.plot, "Bode: " + a.analysis.diagram, m, curves);
  if (!a.json.empty()) {
    nlohmann::json j = linear_model_json(m);
    j["diagram"] = a.analysis.diagram;
    j["frequency_response"] = pairs;
    AtomicFile file(a.json);
    file.stream() << j.dump(2) << "\n";
    file.commit();
  }
  if (a.quiet) return 0;
  print_linear_summary(std::cout, m);
  for (size_t k = 0; k < curves.size(); ++k) {
    const std::string pair = analysis::pair_name(m, curves[k]);
    if (m.loop_transfer) print_margins(std::cout, pair, margins[k]);
    else std::cout << pair << ": bandwidth " << pairs[pair]["bandwidth_hz"].dump() << " Hz\n";
  }
  std::cout << "frequency response (" << a.points << " points, " << a.f_min << " .. " << a.f_max << " Hz) -> " << csv
            << (a.plot.empty() ? "" : ", plot -> " + a.plot) << "\n";
  return 0;
}

}  // namespace

Action add_bode_command(CLI::App& app) {
  auto args = std::make_shared<BodeArgs>();
  CLI::App* sub = app.add_subcommand("bode", "frequency response, Bode plot and stability margins at an operating point");
  add_operating_point_options(*sub, args->analysis);
  add_analysis_point_options(*sub, args->analysis);
  sub->add_option("--f-min", args->f_min, "lowest frequency [Hz] (default 0.01)");
  sub->add_option("--f-max", args->f_max, "highest frequency [Hz] (default 1000)");
  sub->add_option("--points", args->points, "log-spaced frequencies (default 400)");
  sub->add_option("--out", args->out, "CSV: frequency_hz, then mag_db and phase_deg per pair (default out/<diagram>_bode.csv)");
  sub->add_option("--plot", args->plot, "Bode plot PNG (gnuplot)");
  sub->add_option("--json", args->json, "JSON: the linear model and the margins");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  return [args]() { return bode(*args); };
}

}  // namespace blocksim::cli
