// The figures of metrics.h computed one sample at a time, in memory that does not
// grow with the record: what `run --metrics` feeds as the rows stream
// (framework/studies/metric_sink.h), and what the functions over whole records in
// metrics.h feed too, so each figure has one definition (MODEL.md section 3; the
// conventions are metrics.h's: piecewise-linear signals, trapezoid rule, every time
// from the step). Samples come in time order; metrics.h's checks (finite, strictly
// increasing, at least 2 samples) are made as they come and reported at the end.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "framework/studies/metrics.h"

namespace blocksim::metrics {

// metrics.h's checks of (t, y) samples, one sample at a time; the first problem is kept.
class SampleCheck {
 public:
  explicit SampleCheck(std::string what) : what_(std::move(what)) {}
  bool add(double t, double y);  // false for a bad sample (and keeps why)
  // std::invalid_argument "metrics::WHAT: ..." for fewer than 2 samples or the first bad one.
  void throw_if_bad() const;
  std::size_t count() const { return count_; }

 private:
  std::string what_, problem_;
  std::size_t count_ = 0;
  double last_t_ = 0.0;
};

// ISE, IAE and ITAE of an error e(t) as running sums over its intervals (the
// quadratures of metrics.h: trapezoid on e^2; on |e| and (t - t_first)|e| with an
// interval where e changes sign split at its zero).
class ErrorIntegrals {
 public:
  void add(double t, double e);
  double ise() const { return ise_; }
  double iae() const { return iae_; }
  double itae() const { return itae_; }
  double span() const { return started_ ? t_ - t_first_ : 0.0; }  // last time - first time

 private:
  bool started_ = false;
  double t_first_ = 0.0, t_ = 0.0, e_ = 0.0;
  double ise_ = 0.0, iae_ = 0.0, itae_ = 0.0;
};

// The step of a sampled reference as find_step defines it: the first sample that
// departs from the first by more than 1e-12 of the largest |r| so far.
class StepFinder {
 public:
  // True when this sample is the departure (once).
  bool add(double t, double r);
  std::optional<double> departure() const { return departure_; }

 private:
  std::size_t count_ = 0;
  double r0_ = 0.0, scale_ = 0.0;
  std::optional<double> departure_;
};

// The tracking figures of run_metrics.h for an error e = reference - signal: RMSE over
// the whole record, ISE, IAE and ITAE from the step (the first sample at or after
// it, or e interpolated at its instant when it falls between samples), ITAE weighted
// by the time since it.
class TrackingAccumulator {
 public:
  struct Figures {
    double rmse, ise, iae, itae;
  };
  void set_step_time(double t) { step_time_ = t; }  // before the first sample at or after it
  void add(double t, double e);
  Figures finish() const;  // std::invalid_argument for too few or bad samples, or no sample from the step

 private:
  SampleCheck check_{"rmse"};
  ErrorIntegrals whole_, from_step_;
  std::optional<double> step_time_;
  bool has_prev_ = false, stepped_ = false;
  double prev_t_ = 0.0, prev_e_ = 0.0;
};

// Step metrics (step_metrics in metrics.h) of x, one sample at a time. The step's
// time may be set late (set_step_time, before the first sample at or after it: a
// step found in the reference as it streams); its final value given, or taken from
// the reference at the first sample from the step, when the reference must then
// hold it to the end (reference_held()). The steady-state error's window ends at
// t_last, the record's last time, known beforehand (the run's last output time).
class StepAccumulator {
 public:
  struct Setup {
    std::optional<double> step_time;    // [s]; else set_step_time() later
    std::optional<double> final_value;  // else the reference's value at the step
    std::optional<double> x0;           // the starting value; else x at the step (interpolated)
    double t_last = 0.0;                // [s] the record's last sample time
    double tail_window = 1.0;           // [s] the steady-state error's averaging window
  };
  explicit StepAccumulator(const Setup& setup);
  void set_step_time(double t) { step_time_ = t; }
  // One sample; r the reference there (read only when final_value was not given).
  void add(double t, double x, double r = 0.0);
  // False when the final value was taken at the step and the reference left it later.
  bool reference_held() const { return held_; }
  // The figures; std::invalid_argument as step_metrics (too few or bad samples, the
  // step outside the record, a zero step height), std::logic_error when the record
  // did not end at t_last.
  StepMetrics finish() const;

 private:
  void at_step(double t, double x, double r);
  void judge(double t, double x);
  double progress(double x) const { return (x - x0_) * sgn_; }
  void settle(double t, double x);
  void tail_interval(double ta, double xa, double tb, double xb);

  Setup setup_;
  SampleCheck check_{"step_metrics"};
  std::optional<double> step_time_;
  double final_ = 0.0;
  bool held_ = true;
  bool has_prev_ = false;
  double t_first_ = 0.0, tail_from_ = 0.0, prev_t_ = 0.0, prev_x_ = 0.0;
  std::vector<std::pair<double, double>> tail_before_step_;  // (t, x) in the window before the final value is known
  bool stepped_ = false;
  double x0_ = 0.0, h_ = 0.0, sgn_ = 1.0, abs_h_ = 0.0, band_ = 0.0;
  std::optional<double> t10_, t90_;
  bool peak_set_ = false;
  double peak_s_ = 0.0, peak_t_ = 0.0, peak_x_ = 0.0;
  bool any_out_ = false, last_out_ = false;
  double out_t_ = 0.0, out_err_ = 0.0, exit_time_ = 0.0;
  double tail_sum_ = 0.0;
};

}  // namespace blocksim::metrics
