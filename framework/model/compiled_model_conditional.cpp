// The conditional-subsystem part of CompiledModel: initial outputs, and what
// happens at the instant a group wakes, sleeps or fires
// (framework/model/conditional_layout.h).
#include <algorithm>

#include "framework/model/compiled_model.h"

namespace blocksim {
namespace {

using Ranges = std::vector<ConditionalLayout::Range>;

void copy_ranges(const Ranges& ranges, const std::vector<double>& from, double* to) {
  for (const auto& r : ranges) std::copy(from.begin() + r.begin, from.begin() + r.end, to + r.begin);
}

// The level changes that run a triggered subsystem (levels 0 and 1: enable > 0).
bool edge_fires(TriggerEdge edge, int before, int now) {
  if (before == now) return false;
  switch (edge) {
    case TriggerEdge::Rising: return now > before;
    case TriggerEdge::Falling: return now < before;
    case TriggerEdge::Either: return true;
  }
  return false;
}

}  // namespace

void CompiledModel::start_conditionals(double t0, const double* x) {
  const ConditionalLayout& c = L_->conditional;
  if (c.empty()) return;
  ConditionalState& run = ws_.conditional_;
  for (int b : L_->hybrid.zc_blocks) {
    const Slot& s = slots_[static_cast<size_t>(b)];
    s.block->zero_crossings(context(s, t0, x, nullptr, nullptr, Access::ZeroCrossings));
  }
  // The levels from the signals at t0, so that a model evaluated without a
  // simulation (check, trim, linearize) sees each group as its signal has it.
  for (const auto& g : c.groups) {
    const Slot& s = slots_[static_cast<size_t>(g.control)];
    s.block->update_modes(context(s, t0, x, nullptr, nullptr, Access::Modes));
  }
  ws_.refresh_dormant();
  // An inactive group shows its initial output until it first runs; an active one
  // keeps what its blocks computed.
  run.initial_signals = ws_.signals_;
  for (size_t k = 0; k < c.groups.size(); ++k)
    for (const auto& r : c.signals[k]) {
      const double v = c.groups[k].initial_output;
      std::fill(run.initial_signals.begin() + r.begin, run.initial_signals.begin() + r.end, v);
      if (!run.active[k]) std::fill(ws_.signals_.begin() + r.begin, ws_.signals_.begin() + r.end, v);
    }
}

bool CompiledModel::switch_conditionals(double, double* x, bool first) {
  const ConditionalLayout& c = L_->conditional;
  if (c.empty()) return false;
  ConditionalState& run = ws_.conditional_;
  if (first) {
    run.initial_x.assign(x, x + num_states());
    run.initial_xd = ws_.xd_;
  }
  bool changed = false;
  // Parents first: a triggered group fires only inside an active parent, which the
  // refresh below has decided by the time its turn comes.
  for (size_t k = 0; k < c.groups.size(); ++k) {
    const ConditionalGroup& g = c.groups[k];
    const int level = ws_.modes_[static_cast<size_t>(c.level_at[k])];
    const bool parent_active = c.parent[k] < 0 || run.active[static_cast<size_t>(c.parent[k])];
    if (!first && g.kind == ConditionKind::Triggered && parent_active &&
        edge_fires(g.edge, run.level_before[k], level)) {
      run.fired[k] = 1;
      changed = true;
    }
    run.level_before[k] = level;
    ws_.refresh_dormant();
    const bool active = run.active[k] != 0;
    if (!first && g.kind == ConditionKind::Enabled && active != (run.was_active[k] != 0))
      changed |= active ? wake(k, x) : sleep(k);
    run.was_active[k] = active;
  }
  return changed;
}

// states="reset": back to the run's start values (a solver restart follows the instant).
bool CompiledModel::wake(size_t k, double* x) {
  const ConditionalLayout& c = L_->conditional;
  if (!c.groups[k].reset_states) return false;
  ws_.blocks_write();
  copy_ranges(c.states[k], ws_.conditional_.initial_x, x);
  copy_ranges(c.discrete[k], ws_.conditional_.initial_xd, ws_.xd_.data());
  return true;
}

// outputs="reset": the initial outputs, held while the group sleeps.
bool CompiledModel::sleep(size_t k) {
  const ConditionalLayout& c = L_->conditional;
  if (!c.groups[k].reset_outputs) return false;
  ws_.blocks_write();
  copy_ranges(c.signals[k], ws_.conditional_.initial_signals, ws_.signals_.data());
  return true;
}

}  // namespace blocksim
