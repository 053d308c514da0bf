#include "blocks/sources/periodic.h"

#include <cmath>

namespace blocksim::blocks {

double cycle_fraction(double t, double start, double period) {
  const double phase = (t - start) / period;
  double whole = std::floor(phase);
  // The stop time start + k*period divided back may land a few ulps below k.
  if (phase - whole > 1.0 - 1e-9) whole += 1.0;
  const double f = phase - whole;
  return f < 0 ? 0.0 : f;
}

void cycle_edges(double start, double period, std::span<const double> fractions, double t0, double t_end,
                 std::vector<double>& times) {
  const double first = std::max(0.0, std::floor((t0 - start) / period) - 1.0);
  for (double k = first;; k += 1.0) {
    const double cycle = start + k * period;
    if (cycle > t_end) break;
    for (double f : fractions) {
      const double edge = start + (k + f) * period;
      if (edge >= t0 && edge <= t_end && edge >= start) times.push_back(edge);
    }
  }
}

}  // namespace blocksim::blocks
