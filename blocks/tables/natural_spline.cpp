#include "blocks/tables/natural_spline.h"

namespace blocksim::blocks {

std::vector<double> natural_spline_moments(std::span<const double> x, std::span<const double> y) {
  const size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  // Forward elimination of the (n-2) x (n-2) system, then back substitution.
  std::vector<double> diag(n, 0.0), rhs(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    diag[i] = 2 * (h0 + h1);
    rhs[i] = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    if (i > 1) {
      const double w = h0 / diag[i - 1];
      diag[i] -= w * h0;
      rhs[i] -= w * rhs[i - 1];
    }
  }
  for (size_t i = n - 2; i >= 1; --i) {
    const double h1 = x[i + 1] - x[i];
    m[i] = (rhs[i] - h1 * m[i + 1]) / diag[i];
  }
  return m;
}

ValueSlope natural_spline_at(std::span<const double> x, std::span<const double> y,
                             std::span<const double> m, int i, double t) {
  const size_t a = static_cast<size_t>(i), b = a + 1;
  const double h = x[b] - x[a];
  auto cubic = [&](double s) {
    const double r = 1 - s;
    ValueSlope v;
    v.value = r * y[a] + s * y[b] + h * h / 6 * ((r * r * r - r) * m[a] + (s * s * s - s) * m[b]);
    v.slope = y[b] - y[a] + h * h / 6 * ((1 - 3 * r * r) * m[a] + (3 * s * s - 1) * m[b]);
    return v;
  };
  const bool first = i == 0, last = b + 1 == x.size();
  if ((t < 0 && first) || (t > 1 && last)) {
    const double end = t < 0 ? 0.0 : 1.0;
    ValueSlope e = cubic(end);
    e.value += (t - end) * e.slope;
    return e;
  }
  return cubic(t);
}

}  // namespace blocksim::blocks
