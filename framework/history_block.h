// Blocks that read the past of a signal (TransportDelay y = u(t - tau), Memory, the
// previous output of Backlash) inherit HistoryBlock beside Block: it declares which
// ports the engine records and how far back, and reads them. The engine
// (framework/simulation/history_recorder.h) records every declared port after each
// accepted solver step, from the solver's dense output, and at every event instant;
// the reading rules are SignalHistory's (framework/signal_history.h).
//
//   class Delay : public Block, public HistoryBlock {
//     Delay(const Params& p) : tau_(p.scalar("delay")) {
//       u_ = declare_input("u", 1);
//       y_ = declare_output("y", 1, Depends::none());  // the present u is never read
//       past_ = declare_history(u_, tau_, tau_);       // reads u(t - tau): steps <= tau
//     }
//     void outputs(const Context& c) const override {
//       c.out(y_) = delayed(past_, c.time() - tau_, y0_);  // y0 before the start
//     }
//   };
//
// A history is run state, not a parameter: the engine attaches the run's store to
// the block for the run (attach_history) and detaches it after, as a Context's
// pointers are the run's. A block is in one run at a time (framework/model).
#pragma once

#include <string>
#include <vector>

#include "framework/block.h"
#include "framework/param.h"
#include "framework/signal_history.h"

namespace blocksim {

// The parameters every delay block declares (TransportDelay, VariableTransportDelay,
// pneumatic::PneumaticLine), in one place so their names and texts agree: y0 [unit],
// the delayed input's value before the start (a delay-differential equation's
// initial history), and buffer_limit, the most history samples kept (0: no limit;
// more fails the run naming the block; HistoryDecl::max_samples).
void declare_delay_history_params(ParamSchema& s, std::string y0_unit = "-");

// A constant delay's breaking points t0 + k tau, k = 1..kDelayBreakingPoints, that
// are <= t_end, appended to `times` (Block::discontinuities). The delayed signal
// jumps at t0 + tau (from y0 to u(t0)) and, in a delay-differential loop, the
// solution's k-th derivative jumps at t0 + k tau (R. Bellman and K. L. Cooke,
// "Differential-Difference Equations", 1963, ch. 3, the method of steps); a higher
// derivative's jump is beyond BDF's order, so five are enough.
inline constexpr int kDelayBreakingPoints = 5;
void append_delay_breaking_points(double t0, double tau, double t_end, std::vector<double>& times);

// A block-local history: the index of its declaration.
struct History {
  int index = -1;
};

// One declared history.
struct HistoryDecl {
  int port = -1;
  bool output = false;    // an output of the block (its own past), else an input
  double max_delay = 0;   // [s] how far back the block reads; older samples are dropped
  double min_delay = 0;   // [s] the block never reads later than t - min_delay: steps are capped at it
  long max_samples = 0;   // the most samples kept (0: no limit); more is a run failure naming the block
};

class HistoryBlock {
 public:
  virtual ~HistoryBlock() = default;
  const std::vector<HistoryDecl>& histories() const { return decls_; }
  // The engine: the run's store (null: none), whose history `first` is this block's first.
  void attach_history(const SignalHistory* store, int first) const {
    store_ = store;
    first_ = first;
  }

 protected:
  // The past of input u, read at t - tau with tau in [min_delay, max_delay].
  History declare_history(InputPort u, double max_delay, double min_delay = 0, long max_samples = 0);
  // The past of output y, read at the previous step only.
  History declare_history(OutputPort y, long max_samples = 0);

  // Element i of the port's value at time `at`, interpolated; `before` when `at`
  // precedes the run's start (a delay's initial output) or outside a run.
  double delayed(History h, double at, double before, int i = 0) const;
  // d/dt of delayed(h, at, ...): the slope of the recorded past at `at`; 0 before the
  // start or outside a run (where the value is the constant `before`).
  double delayed_slope(History h, double at, int i = 0) const;
  // Element i of the port's value at the last accepted step (or event instant)
  // strictly before c.time(); `before` when there is none (at the start).
  double previous_step(const Context& c, History h, double before, int i = 0) const;

 private:
  std::vector<HistoryDecl> decls_;
  mutable const SignalHistory* store_ = nullptr;
  mutable int first_ = 0;
};

}  // namespace blocksim
