// The hybrid part of CompiledModel: the operations the simulation loop runs at event
// instants (framework/simulation/simulator.h).
#include <algorithm>
#include <cmath>

#include "framework/model/compiled_model.h"

namespace blocksim {

bool CompiledModel::compute_zero_crossings(double t, const double* x, double* g) {
  // Only the outputs the surfaces read, unless more are wanted here anyway: the
  // memo holds this point, or it is an output time, where the row recorded next
  // reads its own (a superset), or the loops' unknowns tie the signals together.
  bool ok = true;
  const HybridLayout& h = L_->hybrid;
  if (ws_.outputs_hold(t, x) || num_algebraic() > 0) {
    ok = compute_outputs(t, x);
  } else if (ws_.is_output_time(t)) {
    ok = compute_row_outputs(t, x);
  } else {
    evaluate_outputs(t, x, zc_steps_);
    ok = check_outputs(t);
  }
  // The surfaces are no input of any output: writing them keeps the memo.
  for (int b : h.zc_blocks) {
    if (ws_.dormant(b)) continue;  // frozen with its subsystem
    const Slot& s = slots_[static_cast<size_t>(b)];
    s.block->zero_crossings(context(s, t, x, nullptr, nullptr, Access::ZeroCrossings));
  }
  const size_t n = static_cast<size_t>(h.num_zc);
  const char* suspended = ws_.suspended_.data();
  const int* owner = h.zc_block.data();
  const double* zc = ws_.zc_.data();
  for (size_t i = 0; i < n; ++i) g[i] = suspended[owner[i]] ? 1.0 : zc[i];
  return ok;
}

bool CompiledModel::update_modes(double t, const double* x) {
  ws_.blocks_write();
  bool changed = false;
  std::vector<int>& modes = ws_.modes_;
  for (int b : L_->hybrid.mode_blocks) {
    if (ws_.dormant(b)) continue;
    const Slot& s = slots_[static_cast<size_t>(b)];
    const HybridView& v = ws_.views_[static_cast<size_t>(b)];
    const size_t n = s.block->modes_decl().size();
    const int lo = v.mode_at[0];
    const int hi = v.mode_at[n - 1] + v.mode_width[n - 1];
    // Modes are few (one or two per block): compare through a small copy.
    int before[16];
    const bool small = hi - lo <= 16;
    if (small) std::copy(modes.begin() + lo, modes.begin() + hi, before);
    std::vector<int> big;
    if (!small) big.assign(modes.begin() + lo, modes.begin() + hi);
    s.block->update_modes(context(s, t, x, nullptr, nullptr, Access::Modes));
    changed |= small ? !std::equal(modes.begin() + lo, modes.begin() + hi, before)
                     : !std::equal(modes.begin() + lo, modes.begin() + hi, big.begin());
  }
  return changed;
}

bool CompiledModel::settle_instant(double t, const double* x, int max_sweeps) {
  for (int k = 0; k < max_sweeps; ++k) {
    evaluate_outputs(t, x, all_steps_);
    if (!update_modes(t, x)) return true;
    ws_.refresh_dormant();  // an enable's level may have changed
  }
  evaluate_outputs(t, x, all_steps_);
  return false;
}

bool CompiledModel::apply_crossings(double t, double* x) {
  ws_.blocks_write();
  const std::vector<double> before(x, x + num_states());
  const std::vector<signed char>& crossed = ws_.crossed();
  for (int b : L_->hybrid.zc_blocks) {
    if (ws_.dormant(b)) continue;
    const Slot& s = slots_[static_cast<size_t>(b)];
    const HybridView& v = ws_.views_[static_cast<size_t>(b)];
    const size_t n = s.block->zero_crossings_decl().size();
    const int lo = v.zc_at[0], hi = v.zc_at[n - 1] + v.zc_width[n - 1];
    if (std::all_of(crossed.begin() + lo, crossed.begin() + hi, [](signed char c) { return c == 0; }))
      continue;
    s.block->on_crossing(context(s, t, x, nullptr, x, Access::Crossing));
  }
  return !std::equal(before.begin(), before.end(), x);
}

bool CompiledModel::modes_stale(double t, const double* x) {
  if (L_->hybrid.mode_blocks.empty()) return false;
  ws_.mode_scratch_ = ws_.modes_;  // sized once: no allocation after the first call
  const bool changed = update_modes(t, x);
  std::copy(ws_.mode_scratch_.begin(), ws_.mode_scratch_.end(), ws_.modes_.begin());
  return changed;
}

void CompiledModel::update_discrete(double t, const double* x) {
  ws_.blocks_write();
  std::copy(ws_.xd_.begin(), ws_.xd_.end(), ws_.xd_next_.begin());
  bool any = false;
  for (int b : L_->hybrid.discrete_blocks) {
    if (ws_.skip_[static_cast<size_t>(b)] || ws_.dormant(b)) continue;
    const Slot& s = slots_[static_cast<size_t>(b)];
    s.block->update(context(s, t, x, nullptr, nullptr, Access::Update));
    any = true;
  }
  if (any) std::copy(ws_.xd_next_.begin(), ws_.xd_next_.end(), ws_.xd_.begin());
}

}  // namespace blocksim
