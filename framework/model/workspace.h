// The mutable state of one run of a compiled model: the signal buffer and the
// per-block pointer tables into it, modes, surface values, crossings, discrete
// states, which discrete blocks are at a hit, the non-finite record, the loops'
// scratch and the outputs memo. Built once per run from the (shared, immutable)
// layout; evaluating allocates nothing.
//
// The outputs memo remembers the point (t, x) at which every output was last
// computed; compute_outputs there again returns at once. Everything else outputs
// depend on changes only through this class: its setters (hits, crossings,
// detection, loop unknowns, a run's start) and blocks_write(), which the model's
// evaluation loops call before any block hook writes the workspace. Each forgets
// the memo, so no caller ever has to.
#pragma once

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "framework/model/model_layout.h"

namespace blocksim {

// Where a non-finite value appeared, for the solver's error message.
struct NonFinite {
  double time = 0;
  std::string what;  // "output 'plant/valve.Av'" or "derivative of state 'plant/piston.v'"
  double value = 0;
};

class Workspace {
 public:
  // Buffers sized for `layout`, the tables and views pointing into them; modes and
  // discrete states zero until start(); detection off (modes follow their signals).
  explicit Workspace(const ModelLayout& layout);
  // The tables point into the buffers: a workspace neither copies nor moves.
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  // A run's start: modes and discrete states to these values, no crossing, nothing
  // suspended, every discrete block evaluated (its outputs before its first hit).
  void start(const std::vector<int>& modes, const std::vector<double>& xd);
  // Back to the state of a new workspace apart from the values: detection off, no
  // hits, no crossings, nothing suspended. What a simulation leaves.
  void finish();

  // Detection on: modes change only at event instants. Off, and for a suspended
  // block, modes follow the signals at every evaluation.
  void set_detection(bool on);
  bool detection() const { return detection_; }
  void suspend(int block);
  bool suspended(int block) const { return suspended_[static_cast<size_t>(block)] != 0; }
  // The discrete blocks of the rates flagged in `hit` run at the next evaluations.
  void set_hits(const std::vector<char>& hit);
  void clear_hits();
  void set_crossings(const std::vector<int>& directions);
  void clear_crossings();
  const std::vector<signed char>& crossed() const { return crossed_; }
  // Which conditional subsystems are active (framework/model/conditional_layout.h),
  // from their control blocks' levels and the triggers fired at this instant; the
  // dormant flags of their members follow. Clearing the crossings ends an instant,
  // and with it every trigger.
  void refresh_dormant();
  bool dormant(int block) const { return dormant_[static_cast<size_t>(block)] != 0; }
  void set_algebraic(const double* z);
  void get_algebraic(double* z) const;

  // The next output time (see CompiledModel::expect_output_at).
  void expect_output_at(double t) { full_outputs_at_ = t; }
  bool is_output_time(double t) const { return t == full_outputs_at_; }

  // The first non-finite value found since the last clear.
  const std::optional<NonFinite>& non_finite() const { return non_finite_; }
  void note_non_finite(NonFinite nf) {
    if (!non_finite_) non_finite_ = std::move(nf);
  }
  void clear_non_finite() { non_finite_.reset(); }

  // The memo: true when every output was last computed at (t, x) and nothing else
  // changed since.
  bool outputs_hold(double t, const double* x) const {
    return memo_valid_ && t == memo_t_ && std::equal(x, x + memo_x_.size(), memo_x_.data());
  }
  // Every output was just computed at (t, x), all finite. Remembered unless modes
  // follow their signals (an evaluation may change them) or the loops' unknowns live
  // in the signal buffer.
  void outputs_computed(double t, const double* x) {
    if (any_follow_ || has_loops_) return;
    memo_valid_ = true;
    memo_t_ = t;
    std::copy(x, x + memo_x_.size(), memo_x_.data());
  }
  // The same for the outputs a row needs (HybridLayout::row_order): true when they,
  // or every output, were last computed at (t, x).
  bool row_outputs_hold(double t, const double* x) const {
    return (memo_valid_ || row_memo_valid_) && t == memo_t_ && std::equal(x, x + memo_x_.size(), memo_x_.data());
  }
  void row_outputs_computed(double t, const double* x) {
    outputs_computed(t, x);
    row_memo_valid_ = memo_valid_;
    memo_valid_ = false;
  }
  // A block hook is about to write the workspace (outputs, modes, discrete states).
  void blocks_write() { memo_valid_ = row_memo_valid_ = false; }

  const std::vector<double>& signals() const { return signals_; }
  const std::vector<int>& modes() const { return modes_; }
  const std::vector<double>& discrete_states() const { return xd_; }
  const std::vector<double>& surfaces() const { return zc_; }

 private:
  friend class CompiledModel;     // the evaluation loops read the tables directly
  friend class AnalyticJacobian;  // reads the tables to index its tangents
  void follow_modes();            // follow_ from detection_ and suspended_

  const ModelLayout& layout_;
  std::vector<double> signals_;
  std::vector<const double*> in_ptr_;  // per global input
  std::vector<double*> out_ptr_;       // per global output
  std::vector<int> modes_, mode_scratch_;
  std::vector<double> zc_;
  std::vector<signed char> crossed_;
  std::vector<double> xd_, xd_next_;
  std::vector<HybridView> views_;           // per block
  std::vector<const HybridView*> view_of_;  // per block; nullptr without hybrid parts
  std::vector<char> follow_;     // per block: update its modes before every evaluation
  bool any_follow_ = false;      // some block's follow is set
  std::vector<char> skip_;       // per block: a discrete block not at a hit now
  std::vector<char> suspended_;  // per block: zero-crossing detection suspended
  // Per block: a member of an inactive conditional subsystem, skipped by every
  // evaluation (framework/model/conditional_layout.h); the groups' run state.
  std::vector<char> dormant_;
  ConditionalState conditional_;
  bool detection_ = false;
  bool has_loops_ = false;
  std::optional<NonFinite> non_finite_;
  bool memo_valid_ = false;
  bool row_memo_valid_ = false;  // only the row's outputs hold at (memo_t_, memo_x_)
  double memo_t_ = 0;
  std::vector<double> memo_x_;  // one per state
  double full_outputs_at_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> loop_scratch_;  // settle_loops: n * (n + 6), allocated at its first solve
};

}  // namespace blocksim
