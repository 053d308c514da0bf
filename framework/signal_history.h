// What a block reads of its recorded past (Block::declare_history): the interface the
// simulation's history store (framework/simulation/history_store.h) implements, so a
// block sees the past through its Context without knowing the engine.
//
// A history is a list of samples (t, value). After every step the solver accepts,
// [t_n, t_n+1], the engine adds three: at t_n + h/3 and t_n + 2h/3 from the solver's
// dense output (CVodeGetDky, RK4's continuous extension) and at t_n+1, the last one
// marked as a step end; at an event instant it adds the value just after the
// instant, also a step end (two samples at one time: a jump). Between two step
// ends the value is the Lagrange polynomial through the samples from the first to
// the second (a cubic for a whole step, as accurate as the solver's interpolant:
// error O(h^4) plus the solver's own); at a jump the later sample wins. Past the
// last sample (a delay shorter than the step being tried) the last step's
// polynomial is extrapolated.
#pragma once

namespace blocksim {

class SignalHistory {
 public:
  virtual ~SignalHistory() = default;
  // True when t is before the first sample (the run's start): the block's initial output.
  virtual bool before_start(int history, double t) const = 0;
  // Element i of history `history` at time t (interpolated, extrapolated past the end).
  virtual double value_at(int history, int i, double t) const = 0;
  // d/dt of value_at: the slope of the same polynomial at t (0 at a single sample).
  virtual double slope_at(int history, int i, double t) const = 0;
  // Element i at the last step end strictly before t; false when there is none.
  virtual bool previous_step(int history, int i, double t, double& value) const = 0;
};

}  // namespace blocksim
