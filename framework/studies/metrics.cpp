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

// s at time `at` (inside [t.front(), t.back()]) on the piecewise-linear interpolant.
double value_at(std::span<const double> t, std::span<const double> s, double at) {
  const auto upper = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  if (upper == 0) return s.front();
  if (upper == t.size()) return s.back();
  const std::size_t i = upper - 1;
  return s[i] + (s[i + 1] - s[i]) * (at - t[i]) / (t[i + 1] - t[i]);
}

// Index of the first sample at or after `at`.
std::size_t first_from(std::span<const double> t, double at) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), at) - t.begin());
}

// First time (from the step at t_step, its first sample `from`) the step-direction
// progress s reaches level.
std::optional<double> first_reach(std::span<const double> t, std::span<const double> s, double level,
                                  double t_step, std::size_t from) {
  if (value_at(t, s, t_step) >= level) return 0.0;
  for (std::size_t i = std::max<std::size_t>(from, 1); i < s.size(); ++i) {
    if (s[i] >= level) return std::max(crossing(t, s, i - 1, level), t_step) - t_step;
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

// Integral of w(t) * |e| over one piece [ta, tb] of the piecewise-linear e, split at
// the zero of e when it changes sign; w is linear in t on the piece (1 or t - t0), so
// the trapezoid on each same-sign part is exact when w = 1.
template <typename Weight>
double abs_piece(double ta, double a, double tb, double b, Weight w) {
  if ((a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0)) {
    const double tz = ta + (tb - ta) * a / (a - b);  // zero of the interpolant
    return 0.5 * w(ta) * std::abs(a) * (tz - ta) + 0.5 * w(tb) * std::abs(b) * (tb - tz);
  }
  return 0.5 * (w(ta) * std::abs(a) + w(tb) * std::abs(b)) * (tb - ta);
}

// Integral of w(t) * |e| dt over the piecewise-linear e.
template <typename Weight>
double abs_integral(std::span<const double> t, std::span<const double> e, Weight w) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) sum += abs_piece(t[i], e[i], t[i + 1], e[i + 1], w);
  return sum;
}

void check_step_values(double x_ref_final, double x0, double tail_window) {
  if (!std::isfinite(x_ref_final) || !std::isfinite(x0)) {
    throw std::invalid_argument("metrics::step_metrics: x_ref_final and x0 must be finite");
  }
  if (x_ref_final - x0 == 0.0) {
    throw std::invalid_argument(
        "metrics::step_metrics: step height x_ref_final - x0 is zero; rise time, settling "
        "band and overshoot are defined relative to it");
  }
  if (!(tail_window > 0.0)) {
    throw std::invalid_argument("metrics::step_metrics: tail_window must be > 0, got " +
                                std::to_string(tail_window));
  }
}

// Settling time from t_step, MODEL.md 3: the last time |x - x_ref| leaves the 2 %
// band; 0 when it is inside from the step on, nullopt when outside at the end.
std::optional<double> settling_time(std::span<const double> t, std::span<const double> x,
                                    double x_ref_final, double band, double t_step) {
  const std::size_t n = t.size();
  std::optional<std::size_t> last_out;
  for (std::size_t i = n; i-- > 0;) {
    if (std::abs(x[i] - x_ref_final) > band) {
      last_out = i;
      break;
    }
  }
  if (!last_out) return 0.0;
  if (*last_out + 1 == n) return std::nullopt;
  const std::size_t i = *last_out;
  const double err_i = x[i] - x_ref_final;
  const double err_next = x[i + 1] - x_ref_final;
  const double level = std::copysign(band, err_i);  // the band edge it crosses
  const double frac = (err_i - level) / (err_i - err_next);
  return std::max(t[i] + frac * (t[i + 1] - t[i]), t_step) - t_step;
}

// The figures of a step at t_step (a time in [t.front(), t.back())) from x0 to
// x_ref_final; the arguments are checked by the callers.
StepMetrics measure_step(std::span<const double> t, std::span<const double> x, double t_step,
                         double x_ref_final, double x0, double tail_window) {
  const double h = x_ref_final - x0;
  const double sgn = h > 0.0 ? 1.0 : -1.0;
  const double abs_h = std::abs(h);
  const std::size_t n = t.size();
  const std::size_t from = first_from(t, t_step);

  StepMetrics m;
  m.step_time = t_step;
  m.step_height = h;

  // Progress along the step direction, so a negative step reads like a positive one.
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = (x[i] - x0) * sgn;

  // Rise time, MODEL.md 3: 10 % -> 90 % of h, first crossings after the step.
  m.t10 = first_reach(t, s, 0.1 * abs_h, t_step, from);
  m.t90 = first_reach(t, s, 0.9 * abs_h, t_step, from);
  if (m.t10 && m.t90) m.rise_time = *m.t90 - *m.t10;

  // Overshoot and peak, MODEL.md 3: max(0, max (x - x_ref) sign h / |h|) * 100 %.
  const auto peak = static_cast<std::size_t>(
      std::max_element(s.begin() + static_cast<std::ptrdiff_t>(from), s.end()) - s.begin());
  m.peak_time = t[peak] - t_step;
  m.peak_value = x[peak];
  m.overshoot_percent = std::max(0.0, (s[peak] - abs_h) / abs_h) * 100.0;

  m.settling_time = settling_time(t, x, x_ref_final, 0.02 * abs_h, t_step);

  // Steady-state error, MODEL.md 3: |mean(x_ref - x)| over the last tail_window,
  // time-weighted (trapezoid) so an uneven sample grid does not bias it.
  const double t_from = std::max(t.front(), t.back() - tail_window);
  std::vector<double> e(n);
  for (std::size_t i = 0; i < n; ++i) e[i] = x_ref_final - x[i];
  m.steady_state_error = std::abs(integral_from(t, e, t_from) / (t.back() - t_from));
  return m;
}

}  // namespace

Step find_step(std::span<const double> t, std::span<const double> r) {
  check_samples("find_step", t, r);
  double scale = 0.0;
  for (double v : r) scale = std::max(scale, std::abs(v));
  const double tolerance = 1e-12 * scale;
  for (std::size_t i = 1; i < r.size(); ++i) {
    if (std::abs(r[i] - r[0]) > tolerance) return {t[i], r.back()};
  }
  return {t.front(), r.back()};
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> x,
                         double x_ref_final, double x0, double tail_window) {
  check_samples("step_metrics", t, x);
  check_step_values(x_ref_final, x0, tail_window);
  return measure_step(t, x, t.front(), x_ref_final, x0, tail_window);
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> x, const Step& step,
                         double tail_window) {
  check_samples("step_metrics", t, x);
  if (!(step.time >= t.front() && step.time < t.back())) {
    throw std::invalid_argument("metrics::step_metrics: the step time " + std::to_string(step.time) +
                                " s is outside the record [" + std::to_string(t.front()) + ", " +
                                std::to_string(t.back()) + ") s");
  }
  const double x0 = value_at(t, x, step.time);
  check_step_values(step.final_value, x0, tail_window);
  return measure_step(t, x, step.time, step.final_value, x0, tail_window);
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
