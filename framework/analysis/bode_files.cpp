#include "framework/analysis/bode_files.h"

#include <iomanip>
#include <locale>

#include "framework/io/output_files.h"
#include "framework/io/plot.h"

namespace blocksim::analysis {

std::string pair_name(const LinearModel& m, const BodeCurve& c) {
  return m.outputs[c.output].name + "/" + m.inputs[c.input].name;
}

void write_bode_csv(const std::string& path, const LinearModel& m, const std::vector<BodeCurve>& curves) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out.imbue(std::locale::classic());
  out << "frequency_hz";
  for (const BodeCurve& c : curves) out << ",mag_db " << pair_name(m, c) << ",phase_deg " << pair_name(m, c);
  out << "\n" << std::setprecision(10);
  const size_t rows = curves.empty() ? 0 : curves.front().frequency.size();
  for (size_t k = 0; k < rows; ++k) {
    out << curves.front().frequency[k];
    for (const BodeCurve& c : curves) out << "," << c.magnitude_db[k] << "," << c.phase_deg[k];
    out << "\n";
  }
  file.commit();
}

void plot_bode(const std::string& csv, const std::string& png, const std::string& title, const LinearModel& m,
               const std::vector<BodeCurve>& curves) {
  PlotSpec spec;
  spec.csv = csv;
  spec.png = png;
  spec.title = title;
  spec.x_column = "frequency_hz";
  spec.x_label = "frequency [Hz]";
  spec.log_x = true;
  PlotPanel magnitude{{}, "magnitude [dB]", std::nullopt}, phase{{}, "phase [deg]", std::nullopt};
  for (const BodeCurve& c : curves) {
    magnitude.series.push_back({"mag_db " + pair_name(m, c), pair_name(m, c), {}});
    phase.series.push_back({"phase_deg " + pair_name(m, c), pair_name(m, c), {}});
  }
  spec.panels = {magnitude, phase};
  plot_csv(spec);
}

}  // namespace blocksim::analysis
