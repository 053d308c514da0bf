#include "framework/analysis/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace blocksim::analysis {

namespace {

using Complex = std::complex<double>;

Complex response(const LinearModel& m, int output, int input, double f) {
  return transfer_at(m, {0, 2 * std::numbers::pi * f})(output, input);
}

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

// The root of h between frequencies a and b (h(a), h(b) of opposite signs), by
// bisection in log frequency.
double bisect(const std::function<double(double)>& h, double a, double b) {
  double ha = h(a);
  for (int i = 0; i < 200 && b / a - 1 > 1e-10; ++i) {
    const double mid = std::sqrt(a * b);
    const double hm = h(mid);
    if ((hm < 0) == (ha < 0)) {
      a = mid;
      ha = hm;
    } else {
      b = mid;
    }
  }
  return std::sqrt(a * b);
}

// The first frequency where |T(f)| drops below |T(0)|/sqrt(2).
std::optional<double> first_drop(const std::function<double(double)>& magnitude, double dc,
                                 const std::vector<double>& f) {
  if (!std::isfinite(dc) || dc <= 0) return std::nullopt;
  auto h = [&](double x) { return magnitude(x) - dc / std::sqrt(2.0); };
  double prev = h(f.front());
  if (prev < 0) return f.front();
  for (size_t k = 1; k < f.size(); ++k) {
    const double now = h(f[k]);
    if (now < 0) return bisect(h, f[k - 1], f[k]);
    prev = now;
  }
  return std::nullopt;
}

// Golden-section search for the largest |S| in [a, b] (log frequency).
std::pair<double, double> refine_peak(const std::function<double(double)>& g, double a, double b) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double la = std::log(a), lb = std::log(b);
  for (int i = 0; i < 100 && lb - la > 1e-10; ++i) {
    const double l1 = lb - r * (lb - la), l2 = la + r * (lb - la);
    if (g(std::exp(l1)) < g(std::exp(l2))) la = l1;
    else lb = l2;
  }
  const double f = std::exp((la + lb) / 2);
  return {f, g(f)};
}

template <class Pick>
std::optional<Crossing> critical(const std::vector<Crossing>& all, Pick key) {
  std::optional<Crossing> best;
  for (const Crossing& c : all)
    if (!best || key(c) < key(*best)) best = c;
  return best;
}

}  // namespace

std::vector<double> log_frequencies(double f_min, double f_max, int n) {
  if (!(f_min > 0) || !(f_max > f_min) || n < 2)
    throw std::invalid_argument("a frequency range needs 0 < f_min < f_max and at least 2 points");
  std::vector<double> f(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) f[k] = f_min * std::pow(f_max / f_min, double(k) / (n - 1));
  return f;
}

BodeCurve bode(const LinearModel& m, int output, int input, const std::vector<double>& frequencies) {
  BodeCurve c{output, input, frequencies, {}, {}};
  double offset = 0, last = 0;
  for (size_t k = 0; k < frequencies.size(); ++k) {
    const Complex g = response(m, output, input, frequencies[k]);
    c.magnitude_db.push_back(20 * std::log10(std::abs(g)));
    double phase = degrees(std::arg(g)) + offset;
    while (k > 0 && phase - last > 180) phase -= 360, offset -= 360;
    while (k > 0 && phase - last < -180) phase += 360, offset += 360;
    c.phase_deg.push_back(phase);
    last = phase;
  }
  return c;
}

LoopMargins loop_margins(const LinearModel& m, int output, int input, const std::vector<double>& f) {
  auto loop = [&](double x) { return response(m, output, input, x); };
  auto log_gain = [&](double x) { return std::log(std::abs(loop(x))); };
  auto imag = [&](double x) { return loop(x).imag(); };
  LoopMargins out;
  for (size_t k = 1; k < f.size(); ++k) {
    const Complex a = loop(f[k - 1]), b = loop(f[k]);
    if ((std::abs(a) < 1) != (std::abs(b) < 1)) {
      const double fc = bisect(log_gain, f[k - 1], f[k]);
      out.gain_crossovers.push_back({fc, degrees(std::arg(-loop(fc)))});
    }
    if ((a.imag() < 0) != (b.imag() < 0) && (a.real() < 0 || b.real() < 0)) {
      const double fp = bisect(imag, f[k - 1], f[k]);
      if (loop(fp).real() < 0) out.phase_crossovers.push_back({fp, -20 * std::log10(std::abs(loop(fp)))});
    }
  }
  out.phase_margin = critical(out.gain_crossovers, [](const Crossing& c) { return std::abs(c.margin); });
  out.gain_margin = critical(out.phase_crossovers, [](const Crossing& c) { return std::abs(c.margin); });

  auto sensitivity = [&](double x) { return 1 / std::abs(1.0 + loop(x)); };
  size_t peak = 0;
  for (size_t k = 1; k < f.size(); ++k)
    if (sensitivity(f[k]) > sensitivity(f[peak])) peak = k;
  std::tie(out.sensitivity_peak_frequency, out.sensitivity_peak) =
      refine_peak(sensitivity, f[peak == 0 ? 0 : peak - 1], f[std::min(peak + 1, f.size() - 1)]);

  auto complementary = [&](double x) { return std::abs(loop(x) / (1.0 + loop(x))); };
  const double l0 = dc_gain(m)(output, input);
  const double t0 = std::isinf(l0) ? 1.0 : std::abs(l0 / (1 + l0));
  out.bandwidth = first_drop(complementary, t0, f);
  const auto cl = closed_loop_poles(m, output, input);
  double largest = 1;
  for (Complex p : cl) largest = std::max(largest, std::abs(p));
  const double tol = 1e-9 * largest;
  const bool none_right = std::all_of(cl.begin(), cl.end(), [&](Complex p) { return p.real() <= tol; });
  out.closed_loop_stable = std::all_of(cl.begin(), cl.end(), [&](Complex p) { return p.real() < -tol; });
  out.closed_loop_marginal = none_right && !out.closed_loop_stable;
  return out;
}

std::optional<double> bandwidth(const LinearModel& m, int output, int input, const std::vector<double>& f) {
  auto magnitude = [&](double x) { return std::abs(response(m, output, input, x)); };
  return first_drop(magnitude, std::abs(dc_gain(m)(output, input)), f);
}

std::vector<std::complex<double>> closed_loop_poles(const LinearModel& m, int output, int input) {
  // u = r - y, y = c x + d u: u = (r - c x)/(1 + d), dx/dt = (A - b c/(1 + d)) x + ...
  const double d = m.D(output, input);
  LinearModel closed = m;
  closed.A = m.A - m.B.col(input) * m.C.row(output) / (1 + d);
  return poles(closed);
}

}  // namespace blocksim::analysis
