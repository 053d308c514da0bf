// Performance metrics over sampled signals (MODEL.md section 3): step-response
// figures for E2 and integral error measures (RMSE for E3/E4, ISE/IAE/ITAE for the
// tuner). Pure functions over (t, y) sample pairs; no dependency on the engine, so
// CSV post-processing, the CLI summary and the tuner all compute the same numbers.
//
// Conventions shared by every function (each computed by metric_accumulators.h):
// - t must be finite and strictly increasing, with at least 2 samples, and every
//   signal the same length as t; otherwise std::invalid_argument says which.
// - The signal between samples is taken as piecewise linear (what the solver's
//   1 ms output grid gives us), so crossings are interpolated linearly and
//   integrals use the trapezoid rule.
// - Every time figure (t10, t90, rise, peak, settling, ITAE's weight) is a duration
//   from the step: its instant is found in the reference (find_step) or given; the
//   overloads without one take the step at t.front(), and the integrals weigh from
//   t.front() (run_metrics.h hands them the samples from the step on).
#pragma once

#include <optional>
#include <span>

namespace blocksim::metrics {

// Step-response figures (MODEL.md section 3, "Metrics (step, E2)").
struct StepMetrics {
  double step_time = 0.0;                 // the step's instant [s, absolute]: every time below is from it
  double step_height = 0.0;               // h = x_ref_final - x0, signed
  std::optional<double> t10;              // first time x reaches x0 + 0.1 h [s from the step]
  std::optional<double> t90;              // first time x reaches x0 + 0.9 h
  std::optional<double> rise_time;        // t90 - t10 [s]; nullopt if 90 % is never reached
  std::optional<double> settling_time;    // last exit from the 2 % band [s]; nullopt: not settled
  double overshoot_percent = 0.0;         // max(0, max((x - x_ref) sign h) / |h|) * 100
  double peak_time = 0.0;                 // time of the extreme of x after the step, in its direction [s]
  double peak_value = 0.0;                // x at peak_time
  double steady_state_error = 0.0;        // |mean(x_ref - x)| over the tail window
};

// A step of the reference: when it is applied and the value it steps to.
struct Step {
  double time = 0.0;         // [s, absolute]
  double final_value = 0.0;  // the reference's value after it (its last sample)
};

// The step of a sampled reference r: at the first sample whose value departs from
// r[0] (by more than 1e-12 of the largest |r| so far: rounding is no step; streamable),
// to r.back(); at t.front() when r never departs (a constant reference, or one
// that is already stepped at the first sample, as the paper's at t = 0).
// std::invalid_argument for bad samples (as step_metrics).
Step find_step(std::span<const double> t, std::span<const double> r);

// Step metrics of x against a constant final reference x_ref_final, starting
// from x0 (normally x(0)), the step at t.front(). Works for negative steps (h < 0) by measuring
// everything along sign(h). tail_window [s] is the averaging window of the
// steady-state error (MODEL.md: the last 1 s); it is clipped to the record length.
// Throws std::invalid_argument for bad samples, h == 0, or tail_window <= 0.
StepMetrics step_metrics(std::span<const double> t, std::span<const double> x,
                         double x_ref_final, double x0, double tail_window = 1.0);

// Travel of an open-loop stroke (the paper's Fig. 6a: "less than 1 s is required in
// charging whilst 2 s elapsed in discharging"), with a band of band_fraction times the
// signal's range (max - min): the extension runs from the first time x leaves x(0) by
// more than the band to the first time it comes within the band of its maximum; the
// retraction from the first time after that it leaves the band below the maximum to
// the first time it comes within the band of the minimum that follows. nullopt where
// the signal never moves, never reaches its maximum band or never comes back.
struct TravelMetrics {
  std::optional<double> extend_time;   // [s]
  std::optional<double> retract_time;  // [s]
};
TravelMetrics travel_metrics(std::span<const double> t, std::span<const double> x, double band_fraction = 0.02);
// Step metrics of x for a step at step.time (inside [t.front(), t.back()), else
// std::invalid_argument) to step.final_value, from x0 = x at the step (interpolated).
// Before the step x is not judged: rise, peak, overshoot and settling look at the
// samples from the step on.
StepMetrics step_metrics(std::span<const double> t, std::span<const double> x, const Step& step,
                         double tail_window = 1.0);

// RMSE = sqrt(1/T * integral e^2 dt), T = t.back() - t.front() (MODEL.md section 3,
// paper eq. 16), trapezoid rule on e^2.
double rmse(std::span<const double> t, std::span<const double> e);

// Integral of e^2 dt, trapezoid rule on e^2.
double ise(std::span<const double> t, std::span<const double> e);

// Integral of |e| dt. Trapezoid rule on |e|, with each interval where e changes
// sign split at its interpolated zero: plain trapezoid on |e| would count a sign
// change as if the error never passed through zero.
double iae(std::span<const double> t, std::span<const double> e);

// Integral of (t - t.front()) * |e| dt, same splitting as iae.
double itae(std::span<const double> t, std::span<const double> e);


}  // namespace blocksim::metrics
