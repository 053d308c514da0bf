#include "framework/studies/metric_accumulators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blocksim::metrics {
namespace {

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

// Time where the line from (ta, sa) to (tb, sb) reaches level, clamped to [ta, tb].
double crossing(double ta, double sa, double tb, double sb, double level) {
  const double ds = sb - sa;
  const double frac = ds == 0.0 ? 0.0 : (level - sa) / ds;
  return ta + std::clamp(frac, 0.0, 1.0) * (tb - ta);
}

void check_step_values(double x_ref_final, double x0, double tail_window) {
  if (!std::isfinite(x_ref_final) || !std::isfinite(x0))
    throw std::invalid_argument("metrics::step_metrics: x_ref_final and x0 must be finite");
  if (x_ref_final - x0 == 0.0)
    throw std::invalid_argument(
        "metrics::step_metrics: step height x_ref_final - x0 is zero; rise time, settling "
        "band and overshoot are defined relative to it");
  if (!(tail_window > 0.0))
    throw std::invalid_argument("metrics::step_metrics: tail_window must be > 0, got " + std::to_string(tail_window));
}

}  // namespace

bool SampleCheck::add(double t, double y) {
  const std::size_t i = count_++;
  if (!problem_.empty()) return false;
  if (!std::isfinite(t) || !std::isfinite(y)) {
    problem_ = "non-finite value at sample " + std::to_string(i);
    return false;
  }
  if (i > 0 && !(t > last_t_)) {
    problem_ = "time must be strictly increasing, but t[" + std::to_string(i) + "] = " + std::to_string(t) +
               " <= t[" + std::to_string(i - 1) + "] = " + std::to_string(last_t_);
    return false;
  }
  last_t_ = t;
  return true;
}

void SampleCheck::throw_if_bad() const {
  const std::string fn = "metrics::" + what_ + ": ";
  if (count_ < 2) throw std::invalid_argument(fn + "need at least 2 samples, got " + std::to_string(count_));
  if (!problem_.empty()) throw std::invalid_argument(fn + problem_);
}

void ErrorIntegrals::add(double t, double e) {
  if (started_) {
    const double t0 = t_first_;
    ise_ += 0.5 * (e_ * e_ + e * e) * (t - t_);
    iae_ += abs_piece(t_, e_, t, e, [](double) { return 1.0; });
    itae_ += abs_piece(t_, e_, t, e, [t0](double ti) { return ti - t0; });
  } else {
    started_ = true;
    t_first_ = t;
  }
  t_ = t;
  e_ = e;
}

bool StepFinder::add(double t, double r) {
  scale_ = std::max(scale_, std::abs(r));
  if (count_++ == 0) {
    r0_ = r;
    return false;
  }
  if (departure_ || !(std::abs(r - r0_) > 1e-12 * scale_)) return false;
  departure_ = t;
  return true;
}

void TrackingAccumulator::add(double t, double e) {
  if (!check_.add(t, e)) return;
  whole_.add(t, e);
  if (!stepped_ && step_time_ && t >= *step_time_) {
    stepped_ = true;
    const double ts = *step_time_;
    if (has_prev_ && t > ts) from_step_.add(ts, prev_e_ + (e - prev_e_) * (ts - prev_t_) / (t - prev_t_));
    from_step_.add(t, e);
  } else if (stepped_) {
    from_step_.add(t, e);
  }
  prev_t_ = t;
  prev_e_ = e;
  has_prev_ = true;
}

TrackingAccumulator::Figures TrackingAccumulator::finish() const {
  check_.throw_if_bad();
  if (!stepped_) throw std::invalid_argument("metrics::tracking: no sample at or after the step");
  // MODEL.md 3 / paper eq. 16: RMSE = sqrt(1/T * integral_0^T e^2 dt).
  return {std::sqrt(whole_.ise() / whole_.span()), from_step_.ise(), from_step_.iae(), from_step_.itae()};
}

StepAccumulator::StepAccumulator(const Setup& setup)
    : setup_(setup), step_time_(setup.step_time), final_(setup.final_value.value_or(0.0)) {}

void StepAccumulator::add(double t, double x, double r) {
  if (!check_.add(t, x)) return;
  if (check_.count() == 1) {
    t_first_ = t;
    tail_from_ = std::max(t, setup_.t_last - setup_.tail_window);
  }
  if (!stepped_ && step_time_ && t >= *step_time_) {
    at_step(t, x, r);
  } else if (stepped_ && !setup_.final_value && r != final_) {
    held_ = false;
  }
  if (has_prev_) {
    if (setup_.final_value || stepped_) {
      tail_interval(prev_t_, prev_x_, t, x);
    } else if (t > tail_from_) {  // the window's rows before the final value is known
      if (tail_before_step_.empty()) tail_before_step_.emplace_back(prev_t_, prev_x_);
      tail_before_step_.emplace_back(t, x);
    }
  }
  if (stepped_) judge(t, x);
  prev_t_ = t;
  prev_x_ = x;
  has_prev_ = true;
}

// The first sample at or after the step: x0 (x at the step, interpolated between this
// sample and the one before), the step height, the window's rows so far integrated,
// the sample before judged for the settling band.
void StepAccumulator::at_step(double t, double x, double r) {
  stepped_ = true;
  const double ts = *step_time_;
  if (!setup_.final_value) final_ = r;
  const bool on_sample = t == ts || !has_prev_;
  x0_ = setup_.x0 ? *setup_.x0 : on_sample ? x : prev_x_ + (x - prev_x_) * (ts - prev_t_) / (t - prev_t_);
  h_ = final_ - x0_;
  sgn_ = h_ > 0.0 ? 1.0 : -1.0;
  abs_h_ = std::abs(h_);
  band_ = 0.02 * abs_h_;
  // Already past a rise level at the step (progress interpolated at its instant).
  const double s_step = on_sample ? progress(x)
                                  : progress(prev_x_) + (progress(x) - progress(prev_x_)) * (ts - prev_t_) /
                                                            (t - prev_t_);
  if (s_step >= 0.1 * abs_h_) t10_ = 0.0;
  if (s_step >= 0.9 * abs_h_) t90_ = 0.0;
  for (std::size_t i = 0; i + 1 < tail_before_step_.size(); ++i)
    tail_interval(tail_before_step_[i].first, tail_before_step_[i].second, tail_before_step_[i + 1].first,
                  tail_before_step_[i + 1].second);
  tail_before_step_.clear();
  // Of the samples before the step only the last can leave the band late enough to
  // count: an exit before it lies before the step, and settling is clamped to it.
  if (has_prev_) settle(prev_t_, prev_x_);
}

// A sample from the step on: rise levels reached (MODEL.md 3: 10 % -> 90 % of h, first
// crossings after the step), the peak along the step's direction, the settling band.
void StepAccumulator::judge(double t, double x) {
  const double ts = *step_time_;
  const double s = progress(x);
  if (has_prev_) {
    const double sp = progress(prev_x_);
    if (!t10_ && s >= 0.1 * abs_h_) t10_ = std::max(crossing(prev_t_, sp, t, s, 0.1 * abs_h_), ts) - ts;
    if (!t90_ && s >= 0.9 * abs_h_) t90_ = std::max(crossing(prev_t_, sp, t, s, 0.9 * abs_h_), ts) - ts;
  }
  if (!peak_set_ || s > peak_s_) {
    peak_set_ = true;
    peak_s_ = s;
    peak_t_ = t;
    peak_x_ = x;
  }
  settle(t, x);
}

// Settling, MODEL.md 3: the last time |x - x_ref| leaves the 2 % band, kept as the
// band edge crossing after the latest sample outside it.
void StepAccumulator::settle(double t, double x) {
  const double err = x - final_;
  if (std::abs(err) > band_) {
    any_out_ = last_out_ = true;
    out_t_ = t;
    out_err_ = err;
  } else if (last_out_) {
    const double level = std::copysign(band_, out_err_);  // the band edge it crosses
    const double frac = (out_err_ - level) / (out_err_ - err);
    exit_time_ = out_t_ + frac * (t - out_t_);
    last_out_ = false;
  }
}

// Steady-state error, MODEL.md 3: |mean(x_ref - x)| over the last tail_window,
// time-weighted (trapezoid), the first, partial interval from x_ref - x interpolated
// at the window's start.
void StepAccumulator::tail_interval(double ta, double xa, double tb, double xb) {
  if (tb <= tail_from_) return;
  double ya = final_ - xa;
  const double yb = final_ - xb;
  if (ta < tail_from_) {
    ya = ya + (yb - ya) * (tail_from_ - ta) / (tb - ta);
    ta = tail_from_;
  }
  tail_sum_ += 0.5 * (ya + yb) * (tb - ta);
}

StepMetrics StepAccumulator::finish() const {
  check_.throw_if_bad();
  if (!step_time_) throw std::logic_error("metrics::StepAccumulator: no step time was set");
  const double ts = *step_time_;
  if (!(ts >= t_first_ && ts < prev_t_))
    throw std::invalid_argument("metrics::step_metrics: the step time " + std::to_string(ts) +
                                " s is outside the record [" + std::to_string(t_first_) + ", " +
                                std::to_string(prev_t_) + ") s");
  if (prev_t_ != setup_.t_last)
    throw std::logic_error("metrics::StepAccumulator: the record ended at " + std::to_string(prev_t_) +
                           " s, not at the expected " + std::to_string(setup_.t_last) + " s");
  check_step_values(final_, x0_, setup_.tail_window);
  StepMetrics m;
  m.step_time = ts;
  m.step_height = h_;
  m.t10 = t10_;
  m.t90 = t90_;
  if (m.t10 && m.t90) m.rise_time = *m.t90 - *m.t10;
  // Overshoot and peak, MODEL.md 3: max(0, max (x - x_ref) sign h / |h|) * 100 %.
  m.peak_time = peak_t_ - ts;
  m.peak_value = peak_x_;
  m.overshoot_percent = std::max(0.0, (peak_s_ - abs_h_) / abs_h_) * 100.0;
  if (!any_out_) m.settling_time = 0.0;
  else if (!last_out_) m.settling_time = std::max(exit_time_, ts) - ts;
  m.steady_state_error = std::abs(tail_sum_ / (setup_.t_last - tail_from_));
  return m;
}

}  // namespace blocksim::metrics
