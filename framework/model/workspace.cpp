#include "framework/model/workspace.h"

namespace blocksim {

Workspace::Workspace(const ModelLayout& L) : layout_(L) {
  const HybridLayout& h = L.hybrid;
  const size_t nb = L.slots.size();
  signals_.assign(static_cast<size_t>(L.num_signals), 0.0);
  out_ptr_.resize(L.out_offset.size());
  for (size_t o = 0; o < out_ptr_.size(); ++o) out_ptr_[o] = signals_.data() + L.out_offset[o];
  in_ptr_.resize(L.in_offset.size());
  for (size_t i = 0; i < in_ptr_.size(); ++i) in_ptr_[i] = signals_.data() + L.in_offset[i];
  modes_.assign(static_cast<size_t>(h.num_modes), 0);
  zc_.assign(static_cast<size_t>(h.num_zc), 0.0);
  crossed_.assign(static_cast<size_t>(h.num_zc), 0);
  xd_.assign(static_cast<size_t>(h.num_xd), 0.0);
  xd_next_ = xd_;
  // The buffers are final: point the views into them.
  views_.resize(nb);
  view_of_.assign(nb, nullptr);
  for (size_t b = 0; b < nb; ++b) {
    if (!h.hybrid[b]) continue;
    const HybridLayout::First& f = h.first[b];
    HybridView& v = views_[b];
    v.modes = modes_.data();
    v.mode_at = h.mode_at.data() + f.mode;
    v.mode_width = h.mode_width.data() + f.mode;
    v.zc = zc_.data();
    v.zc_at = h.zc_at.data() + f.zc;
    v.zc_width = h.zc_width.data() + f.zc;
    v.crossed = crossed_.data();
    v.xd = xd_.data();
    v.xd_next = xd_next_.data();
    v.xd_at = h.xd_at.data() + f.xd;
    v.xd_width = h.xd_width.data() + f.xd;
    view_of_[b] = &v;
  }
  follow_.assign(nb, 0);
  skip_.assign(nb, 0);
  suspended_.assign(nb, 0);
  dormant_.assign(nb, 0);
  const size_t ng = L.conditional.groups.size();
  conditional_.active.assign(ng, 0);
  conditional_.was_active.assign(ng, 0);
  conditional_.fired.assign(ng, 0);
  conditional_.level_before.assign(ng, 0);
  for (int b : h.discrete_blocks) skip_[static_cast<size_t>(b)] = 1;
  has_loops_ = !L.loops.guess.empty();
  memo_x_.assign(static_cast<size_t>(L.num_states), 0.0);
  // Until a simulation takes charge of the events, modes follow their signals: a
  // caller that evaluates the model directly (a Jacobian pattern, a test) sees the
  // blocks as they would be without modes.
  follow_modes();
}

void Workspace::start(const std::vector<int>& modes, const std::vector<double>& xd) {
  blocks_write();
  modes_ = modes;
  xd_ = xd;
  std::fill(crossed_.begin(), crossed_.end(), 0);
  std::fill(suspended_.begin(), suspended_.end(), 0);
  follow_modes();
  for (int b : layout_.hybrid.discrete_blocks) skip_[static_cast<size_t>(b)] = 0;
  std::fill(conditional_.fired.begin(), conditional_.fired.end(), 0);
  refresh_dormant();
}

void Workspace::finish() {
  set_detection(false);
  clear_hits();
  clear_crossings();
}

void Workspace::follow_modes() {
  blocks_write();
  any_follow_ = false;
  for (int b : layout_.hybrid.mode_blocks) {
    follow_[static_cast<size_t>(b)] = !detection_ || suspended_[static_cast<size_t>(b)];
    any_follow_ = any_follow_ || follow_[static_cast<size_t>(b)];
  }
}

void Workspace::set_detection(bool on) {
  detection_ = on;
  follow_modes();
}

void Workspace::suspend(int block) {
  suspended_[static_cast<size_t>(block)] = 1;
  follow_modes();
}

void Workspace::set_hits(const std::vector<char>& hit) {
  blocks_write();
  const HybridLayout& h = layout_.hybrid;
  for (int b : h.discrete_blocks)
    skip_[static_cast<size_t>(b)] = !hit[static_cast<size_t>(h.rate_index[static_cast<size_t>(b)])];
}

void Workspace::clear_hits() {
  blocks_write();
  for (int b : layout_.hybrid.discrete_blocks) skip_[static_cast<size_t>(b)] = 1;
}

void Workspace::set_crossings(const std::vector<int>& directions) {
  blocks_write();
  for (size_t i = 0; i < crossed_.size(); ++i) crossed_[i] = static_cast<signed char>(directions[i]);
}

void Workspace::clear_crossings() {
  blocks_write();
  std::fill(crossed_.begin(), crossed_.end(), 0);
  std::fill(conditional_.fired.begin(), conditional_.fired.end(), 0);
  refresh_dormant();
}

void Workspace::refresh_dormant() {
  const ConditionalLayout& c = layout_.conditional;
  if (c.empty()) return;
  blocks_write();
  for (size_t k = 0; k < c.groups.size(); ++k) {
    const ConditionalGroup& g = c.groups[k];
    const bool own = g.kind == ConditionKind::Enabled ? modes_[static_cast<size_t>(c.level_at[k])] == 1
                                                       : conditional_.fired[k] != 0;
    const int p = c.parent[k];
    conditional_.active[k] = own && (p < 0 || conditional_.active[static_cast<size_t>(p)]);
    // Parents come first: an inner group's members are written again by their own.
    std::fill(dormant_.begin() + g.control + 1, dormant_.begin() + g.end, !conditional_.active[k]);
  }
}

void Workspace::set_algebraic(const double* z) {
  blocks_write();
  const std::vector<int>& guess = layout_.loops.guess;
  for (size_t k = 0; k < guess.size(); ++k) signals_[static_cast<size_t>(guess[k])] = z[k];
}

void Workspace::get_algebraic(double* z) const {
  const std::vector<int>& guess = layout_.loops.guess;
  for (size_t k = 0; k < guess.size(); ++k) z[k] = signals_[static_cast<size_t>(guess[k])];
}

}  // namespace blocksim
