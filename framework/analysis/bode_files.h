// The files of `blocksim bode`: the frequency response as CSV (frequency, then the
// magnitude in dB and the phase in degrees of every input/output pair) and a Bode
// plot of it drawn by gnuplot (framework/io/plot.h: log frequency axis, magnitude
// over phase).
#pragma once

#include <string>
#include <vector>

#include "framework/analysis/frequency_response.h"
#include "framework/analysis/linear_model.h"

namespace blocksim::analysis {

// "x/u": the pair's name, output over input.
std::string pair_name(const LinearModel& m, const BodeCurve& c);

// Columns frequency_hz, "mag_db x/u", "phase_deg x/u", ...; written atomically.
// All curves share one frequency grid.
void write_bode_csv(const std::string& path, const LinearModel& m, const std::vector<BodeCurve>& curves);

// Draws the CSV as two panels; throws std::runtime_error when gnuplot fails.
void plot_bode(const std::string& csv, const std::string& png, const std::string& title, const LinearModel& m,
               const std::vector<BodeCurve>& curves);

}  // namespace blocksim::analysis
