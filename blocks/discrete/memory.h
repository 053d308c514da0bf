// Memory: the input at the previous major step, elementwise (Simulink's Memory):
//   y(t) = u(t_prev),  t_prev the last accepted solver step or event instant before t,
//   y = x0 until the first one (at the start).
// On a discrete diagram (no continuous states) the major steps are the sample hits
// (and the output times), so y[k] = u[k-1] as a UnitDelay's; on a fixed-step run,
// y(t_k) = u(t_k - h); on a variable-step run the lag is the solver's last step,
// whatever the input's rate (for a one-sample lag of a discrete signal in a
// continuous diagram, use UnitDelay). u's values at the steps are the engine's record
// (framework/history_block.h), so a Memory in a loop breaks it (no direct
// feedthrough): the usual fix for an algebraic loop, at the price of that lag.
// Ports: in u (any width), out y (width of u). Parameters: x0 [-].
// Partials: none nonzero (y reads no present input or state).
#pragma once

#include "framework/block.h"
#include "framework/history_block.h"

namespace blocksim::blocks {

class Memory : public Block, public HistoryBlock {
 public:
  static void declare_params(ParamSchema& s);
  explicit Memory(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double x0_;
  InputPort u_;
  OutputPort y_;
  History past_;
};

}  // namespace blocksim::blocks
