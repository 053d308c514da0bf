// The compiled form of a diagram's conditional subsystems (framework/model/
// conditional_group.h) and the per-run state the engine keeps for them.
//
// Each group is active or not; a block of an inactive group ("dormant") is skipped
// by every evaluation loop: its outputs hold, its state derivatives are 0 (its
// states freeze), its discrete states, modes and surfaces are not updated, its
// partials are zero in the analytic Jacobian. A group's activity changes only at
// event instants:
//   enabled:   active while its control block's level mode is 1 (enable > 0); the
//              level switches where the solver locates the enable's crossing, or
//              at a stop where it jumps.
//   triggered: active only during the instant at which the level changes in the
//              group's edge direction (sample and hold of the whole sub-model).
// A nested group is active only while its parent is. At the instant an enabled
// group wakes with states="reset", its states and discrete states go back to their
// values at the start of the run; at the instant it sleeps with outputs="reset", its
// outputs go back to initial_output (CompiledModel::switch_conditionals).
#pragma once

#include <string>
#include <vector>

#include "framework/model/conditional_group.h"

namespace blocksim {

struct ModelLayout;
class Diagram;

struct ConditionalLayout {
  std::vector<ConditionalGroup> groups;  // sorted by control block: a parent before its children
  std::vector<int> parent;       // per group: the innermost group around it, -1
  std::vector<int> level_at;     // per group: offset of its control block's level mode
  std::vector<int> group_of;     // per block: the innermost group it is a member of, -1
  // Per group: the signal elements its members write, as [begin, end) ranges (a
  // Constant's too: the instants' settle evaluates every block, constants included,
  // so a reset one is written again when its group wakes); its members' states and
  // discrete states, likewise.
  struct Range {
    int begin = 0, end = 0;
  };
  std::vector<std::vector<Range>> signals, states, discrete;
  bool empty() const { return groups.empty(); }
};

// One run's part: which groups are active, what they reset to.
struct ConditionalState {
  std::vector<char> active, was_active, fired;  // per group
  std::vector<int> level_before;                // per group: the level at the last instant
  std::vector<double> initial_signals;  // the signal buffer at the start, members at initial_output
  std::vector<double> initial_x, initial_xd;  // states at the start (reset states)
};

// Lays out the conditional groups of `d` into L.conditional (after the hybrid
// layout). InputError at the <subsystem> for an enable or trigger signal wider than
// 1, a triggered subsystem with continuous states, discrete blocks or conditional
// subsystems inside.
void lay_out_conditionals(ModelLayout& L, const Diagram& d);

}  // namespace blocksim
