// Frequency response of a linear model (linear_model.h) and the stability margins of
// a loop transfer L(s).
//
// G(jw) is evaluated exactly at every frequency (a complex LU solve of (jwI - A)),
// so a crossing found between two samples of a log-spaced grid is refined by
// bisection on the exact function, in log frequency, to 1e-10 relative:
//   gain crossover:  |L(jw)| = 1,  phase margin PM = angle(-L(jw)) in (-180, 180] deg
//                    (180 deg + angle L, wrapped: no phase unwrapping is needed);
//   phase crossover: Im L(jw) = 0 with Re L(jw) < 0, gain margin GM = -20 log10 |L| dB.
// The margins reported are the ones closest to instability (smallest |PM| and
// |GM|); all crossings are listed. They are the classical margins of the loop closed
// by unit negative feedback, meaningful when that closed loop is stable, which
// closed_loop_poles tells.
// Sensitivity peak Ms = max |S(jw)|, S = 1/(1 + L), on the grid refined by golden-
// section search around the largest sample (1/Ms is the distance of the Nyquist curve
// from -1). Bandwidth: the first frequency where |T(jw)| falls 3 dB below |T(0)|,
// T = L/(1 + L) for a loop, or G itself for a plain transfer.
#pragma once

#include <complex>
#include <optional>
#include <vector>

#include "framework/analysis/linear_model.h"

namespace blocksim::analysis {

// n frequencies [Hz] log-spaced from f_min to f_max (both included).
std::vector<double> log_frequencies(double f_min, double f_max, int n);

struct BodeCurve {
  int output = 0, input = 0;
  std::vector<double> frequency;  // [Hz]
  std::vector<double> magnitude_db;
  std::vector<double> phase_deg;  // unwrapped along frequency, starting in (-180, 180]
};

BodeCurve bode(const LinearModel& m, int output, int input, const std::vector<double>& frequencies);

struct Crossing {
  double frequency = 0;  // [Hz]
  double margin = 0;     // PM [deg] at a gain crossover, GM [dB] at a phase crossover
};

struct LoopMargins {
  std::vector<Crossing> gain_crossovers, phase_crossovers;
  std::optional<Crossing> phase_margin, gain_margin;  // the critical ones
  double sensitivity_peak = 0;  // Ms
  double sensitivity_peak_frequency = 0;  // [Hz]
  std::optional<double> bandwidth;  // [Hz] of T = L/(1 + L); none if above the grid
  // The unit-feedback loop's poles: stable when every one has Re s < -tol, marginal
  // when none has Re s > tol but some lie on the axis within tol (an exact integrator
  // or a conserved quantity, such as closed chambers' air masses), tol = 1e-9 max(1, |p|max).
  bool closed_loop_stable = false;
  bool closed_loop_marginal = false;
};

// The margins of L = G(output, input) over the grid's range.
LoopMargins loop_margins(const LinearModel& m, int output, int input, const std::vector<double>& frequencies);

// The -3 dB bandwidth of G(output, input) itself; none when it stays above within the grid.
std::optional<double> bandwidth(const LinearModel& m, int output, int input, const std::vector<double>& frequencies);

// Poles of the loop closed by u = r - y around L = G(output, input).
std::vector<std::complex<double>> closed_loop_poles(const LinearModel& m, int output, int input);

}  // namespace blocksim::analysis
