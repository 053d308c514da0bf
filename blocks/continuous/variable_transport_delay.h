// VariableTransportDelay: the input delayed by a time that is itself an input
// (Simulink's Variable Transport Delay, "variable time delay"), elementwise:
//   y(t) = u(t - d(t)),  d(t) = clamp(tau(t), 0, max_delay),   y = y0 where t - d < t0
// The clamp is the documented rule for a delay out of range: a negative tau reads
// the newest past (d = 0), a tau beyond max_delay reads max_delay back (the
// history keeps no more). u's past is the engine's record of the solver's dense
// output (framework/history_block.h). The step is not capped (d may reach 0): a
// delay shorter than the step being tried reads the last accepted step's cubic,
// extrapolated over at most that step (y then lags u by at most one step where d is
// near 0; cap the step with max_step for more).
// y depends directly on tau, not on u: a loop through u is not algebraic.
// Ports: in u (any width), tau [s] (scalar); out y (width of u).
// Parameters: max_delay [s] > 0; y0 [-] (u before the start) and buffer_limit [-]
// (0: no limit), declared by declare_delay_history_params (framework/history_block.h).
// Partials: dy/dtau = -u'(t - d), the slope of the recorded cubic, where the clamp
// is inactive (0 < tau < max_delay), else 0; dy/du = 0 (the present u is never read).
#pragma once

#include "framework/block.h"
#include "framework/history_block.h"

namespace blocksim::blocks {

class VariableTransportDelay : public Block, public HistoryBlock {
 public:
  static void declare_params(ParamSchema& s);
  explicit VariableTransportDelay(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double max_delay_, y0_;
  InputPort u_, tau_;
  OutputPort y_;
  History past_;
};

}  // namespace blocksim::blocks
