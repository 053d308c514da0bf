// TransportDelay: the input delayed by a fixed time, elementwise (Simulink's
// Transport Delay; a dead time e^{-s tau}):
//   y(t) = u(t - tau)   for t - tau >= t0,      y(t) = y0   before (t < t0 + tau)
// u's past is the engine's record of the solver's dense output (framework/
// history_block.h): a cubic per accepted step, as accurate as the solver's own
// interpolant, so y follows u(t - tau) to about the run's rtol. The step is capped
// at tau (a step never reads its own unaccepted values). Breaking points: where y
// jumps (t0 + tau, from y0 to u(t0)) and, in a delay-differential loop, where the
// solution's derivatives jump (t0 + k tau: the k-th derivative, R. Bellman and K. L.
// Cooke, "Differential-Difference Equations", 1963, ch. 3, the method of steps),
// are solver stops for k = 1..5 (append_delay_breaking_points, framework/history_block.h);
// so are the diagram's other edges moved by k tau (HistoryRecorder::stops), where a
// delayed edge arrives.
// No direct feedthrough: a loop through a TransportDelay is not algebraic.
// Ports: in u (any width), out y (width of u).
// Parameters: delay tau [s] > 0; y0 [-] (u before the start: the output until
// t0 + tau) and buffer_limit [-] (the most samples kept, 0: no limit; more fails the
// run naming the block), declared by declare_delay_history_params.
// Partials: none nonzero (y reads no present input or state).
#pragma once

#include "framework/block.h"
#include "framework/history_block.h"

namespace blocksim::blocks {

class TransportDelay : public Block, public HistoryBlock {
 public:
  static void declare_params(ParamSchema& s);
  explicit TransportDelay(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double tau_, y0_;
  InputPort u_;
  OutputPort y_;
  History past_;
};

}  // namespace blocksim::blocks
