#include "framework/studies/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace blocksim::metrics {
namespace {

// Every metric needs a proper time axis; a silent NaN or a duplicated time stamp
// would otherwise give a plausible-looking but wrong number.
void check_samples(const char* what, std::span<const double> t, std::span<const double> y) {
  const std::string fn = std::string("metrics::") + what + ": ";
  if (t.size() != y.size()) {
    throw std::invalid_argument(fn + "time and signal differ in length (" +
                                std::to_string(t.size()) + " vs " + std::to_string(y.size()) +
                                " samples)");
  }
  if (t.size() < 2) {
    throw std::invalid_argument(fn + "need at least 2 samples, got " + std::to_string(t.size()));
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i])) {
      throw std::invalid_argument(fn + "non-finite value at sample " + std::to_string(i));
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw std::invalid_argument(fn + "time must be strictly increasing, but t[" +
                                  std::to_string(i) + "] = " + std::to_string(t[i]) +
                                  " <= t[" + std::to_string(i - 1) + "] = " +
                                  std::to_string(t[i - 1]));
    }
  }
}

// Time where the linear interpolant between samples i and i+1 of s reaches level.
double crossing(std::span<const double> t, std::span<const double> s, std::size_t i,
                double level) {
  const double ds = s[i + 1] - s[i];
  const double frac = ds == 0.0 ? 0.0 : (level - s[i]) / ds;
  return t[i] + std::clamp(frac, 0.0, 1.0) * (t[i + 1] - t[i]);
}

// First time (from t.front()) the step-direction progress s reaches level.
std::optional<double> first_reach(std::span<const double> t, std::span<const double> s,
                                  double level) {
  if (s[0] >= level) return 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i] >= level) return crossing(t, s, i - 1, level) - t.front();
  }
  return std::nullopt;
}

// Integral over [t_from, t.back()] of the piecewise-linear y, trapezoid rule; the
// first, partial interval uses the interpolated value at t_from.
double integral_from(std::span<const double> t, std::span<const double> y, double t_from) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i + 1] <= t_from) continue;
    double ta = t[i];
    double ya = y[i];
    if (ta < t_from) {
      ya = y[i] + (y[i + 1] - y[i]) * (t_from - t[i]) / (t[i + 1] - t[i]);
      ta = t_from;
    }
    sum += 0.5 * (ya + y[i + 1]) * (t[i + 1] - ta);
  }
  return sum;
}

// Integral of w(t) * |e| over piecewise-linear e; w is linear in t (1 or t - t0),
// so the trapezoid on each same-sign piece is exact when w = 1.
template <typename Weight>
double abs_integral(std::span<const double> t, std::span<const double> e, Weight w) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double a = e[i];
    const double b = e[i + 1];
    if ((a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0)) {
      const double tz = t[i] + (t[i + 1] - t[i]) * a / (a - b);  // zero of the interpolant
      sum += 0.5 * w(t[i]) * std::abs(a) * (tz - t[i]);
      sum += 0.5 * w(t[i + 1]) * std::abs(b) * (t[i + 1] - tz);
    } else {
      sum += 0.5 * (w(t[i]) * std::abs(a) + w(t[i + 1]) * std::abs(b)) * (t[i + 1] - t[i]);
    }
  }
  return sum;
}

}  // namespace

StepMetrics step_metrics(std::span<const double> t, std::span<const double> x,
                         double x_ref_final, double x0, double tail_window) {
  check_samples("step_metrics", t, x);
  if (!std::isfinite(x_ref_final) || !std::isfinite(x0)) {
    throw std::invalid_argument("metrics::step_metrics: x_ref_final and x0 must be finite");
  }
  const double h = x_ref_final - x0;
  if (h == 0.0) {
    throw std::invalid_argument(
        "metrics::step_metrics: step height x_ref_final - x0 is zero; rise time, settling "
        "band and overshoot are defined relative to it");
  }
  if (!(tail_window > 0.0)) {
    throw std::invalid_argument("metrics::step_metrics: tail_window must be > 0, got " +
                                std::to_string(tail_window));
  }
  const double sgn = h > 0.0 ? 1.0 : -1.0;
  const double abs_h = std::abs(h);
  const std::size_t n = t.size();

  StepMetrics m;
  m.step_height = h;

  // Progress along the step direction, so a negative step reads like a positive one.
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = (x[i] - x0) * sgn;

  // Rise time, MODEL.md 3: 10 % -> 90 % of h, first crossings.
  m.t10 = first_reach(t, s, 0.1 * abs_h);
  m.t90 = first_reach(t, s, 0.9 * abs_h);
  if (m.t10 && m.t90) m.rise_time = *m.t90 - *m.t10;

  // Overshoot and peak, MODEL.md 3: max(0, max (x - x_ref) sign h / |h|) * 100 %.
  const auto peak = static_cast<std::size_t>(std::max_element(s.begin(), s.end()) - s.begin());
  m.peak_time = t[peak] - t.front();
  m.peak_value = x[peak];
  m.overshoot_percent = std::max(0.0, (s[peak] - abs_h) / abs_h) * 100.0;

  // Settling time, MODEL.md 3: last time |x - x_ref| leaves the 2 % band.
  const double band = 0.02 * abs_h;
  std::optional<std::size_t> last_out;
  for (std::size_t i = n; i-- > 0;) {
    if (std::abs(x[i] - x_ref_final) > band) {
      last_out = i;
      break;
    }
  }
  if (!last_out) {
    m.settling_time = 0.0;  // inside the band from the first sample on
  } else if (*last_out + 1 < n) {
    const std::size_t i = *last_out;
    const double err_i = x[i] - x_ref_final;
    const double err_next = x[i + 1] - x_ref_final;
    const double level = std::copysign(band, err_i);  // the band edge it crosses
    const double frac = (err_i - level) / (err_i - err_next);
    m.settling_time = t[i] + frac * (t[i + 1] - t[i]) - t.front();
  }  // else outside at the end: not settled (nullopt)

  // Steady-state error, MODEL.md 3: |mean(x_ref - x)| over the last tail_window,
  // time-weighted (trapezoid) so an uneven sample grid does not bias it.
  const double t_from = std::max(t.front(), t.back() - tail_window);
  std::vector<double> e(n);
  for (std::size_t i = 0; i < n; ++i) e[i] = x_ref_final - x[i];
  m.steady_state_error = std::abs(integral_from(t, e, t_from) / (t.back() - t_from));
  return m;
}

double ise(std::span<const double> t, std::span<const double> e) {
  check_samples("ise", t, e);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    sum += 0.5 * (e[i] * e[i] + e[i + 1] * e[i + 1]) * (t[i + 1] - t[i]);
  }
  return sum;
}

double rmse(std::span<const double> t, std::span<const double> e) {
  check_samples("rmse", t, e);
  // MODEL.md 3 / paper eq. 16: RMSE = sqrt(1/T * integral_0^T e^2 dt).
  return std::sqrt(ise(t, e) / (t.back() - t.front()));
}

double iae(std::span<const double> t, std::span<const double> e) {
  check_samples("iae", t, e);
  return abs_integral(t, e, [](double) { return 1.0; });
}

double itae(std::span<const double> t, std::span<const double> e) {
  check_samples("itae", t, e);
  const double t0 = t.front();
  return abs_integral(t, e, [t0](double ti) { return ti - t0; });
}

TravelMetrics travel_metrics(std::span<const double> t, std::span<const double> x, double band_fraction) {
  check_samples("travel_metrics", t, x);
  if (!(band_fraction > 0.0 && band_fraction < 0.5))
    throw std::invalid_argument("metrics::travel_metrics: band_fraction must lie in (0, 0.5)");
  const auto [lowest, highest] = std::minmax_element(x.begin(), x.end());
  const double band = band_fraction * (*highest - *lowest);
  TravelMetrics m;
  const std::size_t n = x.size();
  std::size_t i = 0;
  while (i < n && std::abs(x[i] - x[0]) <= band) ++i;
  if (i == n || band == 0.0) return m;
  const double moved = t[i];
  while (i < n && x[i] < *highest - band) ++i;
  if (i == n) return m;
  m.extend_time = t[i] - moved;
  while (i < n && x[i] >= *highest - band) ++i;
  if (i == n) return m;
  const double left = t[i];
  const double floor = *std::min_element(x.begin() + static_cast<std::ptrdiff_t>(i), x.end());
  while (i < n && x[i] > floor + band) ++i;
  if (i < n) m.retract_time = t[i] - left;
  return m;
}

}  // namespace blocksim::metrics
