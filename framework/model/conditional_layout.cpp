// lay_out_conditionals: the groups' members, parents and buffer ranges, and the
// checks a conditional subsystem must pass to compile.
#include "framework/model/conditional_layout.h"

#include <algorithm>

#include "framework/model/diagram.h"
#include "framework/model/model_layout.h"

namespace blocksim {
namespace {

using Range = ConditionalLayout::Range;

void add_range(std::vector<Range>& ranges, int begin, int end) {
  if (begin == end) return;
  if (!ranges.empty() && ranges.back().end == begin) ranges.back().end = end;
  else ranges.push_back({begin, end});
}

// The control block reads one scalar: its level is the sign of that value.
void check_control(const ConditionalGroup& g, const ModelLayout& L, const Diagram& d) {
  const int gi = L.slots[static_cast<size_t>(g.control)].in_first;
  const int width = L.in_width[static_cast<size_t>(gi)];
  if (width == 1) return;
  const std::string signal = d.output_name(L.output_port_of(L.hybrid.input_source[static_cast<size_t>(gi)]));
  const char* what = g.kind == ConditionKind::Enabled ? "enable" : "trigger";
  throw InputError(g.where, describe(g) + ": its " + what + " signal '" + signal + "' has width " +
                                std::to_string(width) + "; an " + std::string(what) +
                                " signal must be a scalar (width 1): pick one element with a Selector or Demux");
}

// A triggered subsystem runs only at its trigger instants: nothing inside it may
// need time to pass (continuous states) or keep its own clock (a sample time).
void check_triggered_member(const ConditionalGroup& g, const BlockInstance& b, bool is_control) {
  std::string why;
  if (is_control) why = "is itself conditional; a conditional subsystem inside a triggered one is not supported";
  else if (b.block->num_states() > 0)
    why = "has continuous states, which a subsystem that runs only at its trigger instants cannot integrate "
          "(Simulink refuses them too); move it out, or use an enabled subsystem";
  else if (b.block->sample_time().is_discrete())
    why = "has a sample time of its own; inside a triggered subsystem blocks run at the trigger instants only";
  if (why.empty()) return;
  const std::string path = is_control ? b.path.substr(0, b.path.rfind('/')) : b.path;
  throw InputError(g.where, describe(g) + ": '" + path + "' (" + b.type + ") " + why);
}

void lay_out_members(ConditionalLayout& c, size_t k, const ModelLayout& L, const Diagram& d,
                     const std::vector<char>& is_control) {
  const ConditionalGroup& g = c.groups[k];
  const HybridLayout& h = L.hybrid;
  const auto& blocks = d.blocks();
  for (int b = g.control + 1; b < g.end; ++b) {
    const auto ub = static_cast<size_t>(b);
    const Block& block = *blocks[ub].block;
    if (g.kind == ConditionKind::Triggered) check_triggered_member(g, blocks[ub], is_control[ub] != 0);
    c.group_of[ub] = static_cast<int>(k);
    const ModelLayout::Slot& s = L.slots[ub];
    for (size_t o = 0; o < block.outputs_decl().size(); ++o) {
      const size_t go = static_cast<size_t>(s.out_first) + o;
      add_range(c.signals[k], L.out_offset[go], L.out_offset[go] + L.out_width[go]);
    }
    add_range(c.states[k], s.x_offset, s.x_offset + block.num_states());
    const HybridLayout::First& f = h.first[ub];
    for (size_t e = 0; e < block.discrete_states().size(); ++e) {
      const int at = h.xd_at[static_cast<size_t>(f.xd) + e];
      add_range(c.discrete[k], at, at + h.xd_width[static_cast<size_t>(f.xd) + e]);
    }
  }
}

}  // namespace

void lay_out_conditionals(ModelLayout& L, const Diagram& d) {
  ConditionalLayout& c = L.conditional;
  c = ConditionalLayout{};
  c.groups = d.conditionals();
  if (c.groups.empty()) return;
  const size_t nb = d.blocks().size(), ng = c.groups.size();
  c.group_of.assign(nb, -1);
  c.parent.assign(ng, -1);
  c.level_at.assign(ng, 0);
  c.signals.resize(ng);
  c.states.resize(ng);
  c.discrete.resize(ng);
  std::vector<char> is_control(nb, 0);
  for (const auto& g : c.groups) is_control[static_cast<size_t>(g.control)] = 1;
  for (size_t k = 0; k < ng; ++k) {
    const ConditionalGroup& g = c.groups[k];
    const auto control = static_cast<size_t>(g.control);
    if (d.blocks()[control].block->modes_decl().empty() || d.blocks()[control].block->inputs().size() != 1)
      throw InputError(g.where, describe(g) + ": block '" + d.blocks()[control].path +
                                    "' is no enable or trigger port (one input, a level mode)");
    check_control(g, L, d);
    c.parent[k] = c.group_of[control];
    c.level_at[k] = L.hybrid.mode_at[static_cast<size_t>(L.hybrid.first[control].mode)];
    lay_out_members(c, k, L, d, is_control);
  }
}

}  // namespace blocksim
