// lay_out_hybrid: where every block's modes, surfaces and discrete states sit, the
// sample rates and the rate check, and the orders the evaluation loops run.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/model/hybrid_layout.h"
#include "framework/model/model_layout.h"

namespace blocksim {
namespace {

// A signal's rate for the compile-time rate check: a lattice where Unknown is below
// everything and Constant joins any rate without changing it.
struct Rate {
  enum Kind { Unknown, Constant, Discrete, Mixed, Continuous } kind = Unknown;
  double period = 0, offset = 0;

  bool same_discrete(const Rate& o) const {
    return kind == Discrete && o.kind == Discrete && same_time(period, o.period) && same_time(offset, o.offset);
  }
  static bool same_time(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); }
  bool operator==(const Rate& o) const { return kind == o.kind && (kind != Discrete || same_discrete(o)); }

  static Rate of(const SampleTime& st) {
    if (st.is_continuous()) return {Continuous};
    if (st.is_constant()) return {Constant};
    if (st.is_discrete()) return {Discrete, st.period, st.offset};
    return {Unknown};
  }
  Rate join(const Rate& o) const {
    if (kind == Unknown || kind == Constant) return o.kind == Unknown ? *this : o;
    if (o.kind == Unknown || o.kind == Constant) return *this;
    if (kind == Continuous || o.kind == Continuous) return {Continuous};
    if (same_discrete(o)) return *this;
    return {Mixed};
  }
  std::string text() const {
    std::ostringstream s;
    switch (kind) {
      case Unknown:
      case Continuous: return "continuous";
      case Constant: return "constant";
      case Mixed: return "of several rates";
      case Discrete:
        s << "discrete with sample time " << period << " s";
        if (offset != 0) s << " (offset " << offset << " s)";
        return s.str();
    }
    return "";
  }
};

int resolve(const Width& w, std::span<const int> input_widths) {
  return w.same_as_input >= 0 ? input_widths[static_cast<size_t>(w.same_as_input)] : w.fixed;
}


using Blocks = std::vector<BlockInstance>;

// Per block, diagram order: its declarations' offsets and widths, its surfaces' names.
void declare(HybridLayout& h, const Blocks& blocks, const ModelLayout& L) {
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = *blocks[b].block;
    std::span<const int> widths(L.in_width.data() + L.slots[b].in_first, block.inputs().size());
    h.first[b] = {static_cast<int>(h.mode_at.size()), static_cast<int>(h.zc_at.size()),
                  static_cast<int>(h.xd_at.size())};
    for (const auto& m : block.modes_decl()) {
      const int w = resolve(m.width, widths);
      h.mode_at.push_back(h.num_modes);
      h.mode_width.push_back(w);
      h.num_modes += w;
    }
    for (const auto& z : block.zero_crossings_decl()) {
      const int w = resolve(z.width, widths);
      h.zc_at.push_back(h.num_zc);
      h.zc_width.push_back(w);
      h.num_zc += w;
      for (int e = 0; e < w; ++e) {
        h.zc_block.push_back(static_cast<int>(b));
        h.zc_name.push_back(w == 1 ? z.name : z.name + "[" + std::to_string(e + 1) + "]");
        h.zc_direction.push_back(static_cast<int>(z.direction));
      }
    }
    for (const auto& d : block.discrete_states()) {
      const int w = resolve(d.width, widths);
      h.xd_at.push_back(h.num_xd);
      h.xd_width.push_back(w);
      h.num_xd += w;
    }
    h.hybrid[b] = block.is_hybrid();
    if (!block.modes_decl().empty()) h.mode_blocks.push_back(static_cast<int>(b));
    if (!block.zero_crossings_decl().empty()) h.zc_blocks.push_back(static_cast<int>(b));
  }
}

// Each block's declared or default sample time; inherited blocks take the join of
// their inputs' rates, to a fixed point (the lattice is finite).
std::vector<Rate> signal_rates(const Blocks& blocks, const ModelLayout& L) {
  const size_t nb = blocks.size();
  std::vector<Rate> rate(nb);
  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    const SampleTime st = block.sample_time();
    if (st.is_discrete() && block.num_states() > 0)
      throw InputError(blocks[b].where, "block '" + blocks[b].path + "' (" + blocks[b].type +
                                            ") has a discrete sample time and continuous states");
    rate[b] = Rate::of(st);
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t b = 0; b < nb; ++b) {
      if (!blocks[b].block->sample_time().is_inherited()) continue;
      Rate r;
      for (size_t i = 0; i < blocks[b].block->inputs().size(); ++i) {
        const int gi = L.slots[b].in_first + static_cast<int>(i);
        r = r.join(rate[static_cast<size_t>(L.diagram_block_of_output(L.hybrid.input_source[static_cast<size_t>(gi)]))]);
      }
      if (!(r == rate[b])) rate[b] = r, changed = true;
    }
  }
  return rate;
}

// Rate transitions are explicit: a discrete block whose inputs must share its rate
// reads only constants and signals of that rate.
void check_rate_transitions(const Diagram& d, const ModelLayout& L, const std::vector<Rate>& rate, size_t b) {
  const BlockInstance& bi = d.blocks()[b];
  const Block& block = *bi.block;
  const SampleTime st = block.sample_time();
  if (block.input_rates() != InputRates::Same) return;
  for (size_t i = 0; i < block.inputs().size(); ++i) {
    const int source = L.hybrid.input_source[static_cast<size_t>(L.slots[b].in_first) + i];
    const Rate& in = rate[static_cast<size_t>(L.diagram_block_of_output(source))];
    if (in.kind == Rate::Constant || in.same_discrete(rate[b])) continue;
    std::ostringstream m;
    m << "input '" << bi.path << "." << block.inputs()[i].name << "' of the discrete block '" << bi.path << "' ("
      << bi.type << ", sample time " << st.period << " s) comes from '" << d.output_name(L.output_port_of(source))
      << "', which is " << in.text() << "; rate transitions are explicit: sample it with a ZeroOrderHold or a "
      << "RateTransition of sample time " << st.period << " s";
    throw InputError(bi.where, m.str());
  }
}

// The discrete blocks grouped by rate, the rates sorted by period then offset.
void group_rates(HybridLayout& h, const Diagram& d, const ModelLayout& L, const std::vector<Rate>& rate) {
  const Blocks& blocks = d.blocks();
  for (size_t b = 0; b < blocks.size(); ++b) {
    const SampleTime st = blocks[b].block->sample_time();
    if (!st.is_discrete()) continue;
    check_rate_transitions(d, L, rate, b);
    auto it = std::find_if(h.rates.begin(), h.rates.end(), [&](const SampleRate& sr) {
      return Rate::same_time(sr.period, st.period) && Rate::same_time(sr.offset, st.offset);
    });
    if (it == h.rates.end()) it = h.rates.insert(h.rates.end(), SampleRate{st.period, st.offset, {}});
    it->blocks.push_back(static_cast<int>(b));
    h.discrete_blocks.push_back(static_cast<int>(b));
  }
  std::sort(h.rates.begin(), h.rates.end(), [](const SampleRate& a, const SampleRate& c) {
    return a.period < c.period || (a.period == c.period && a.offset < c.offset);
  });
  for (size_t r = 0; r < h.rates.size(); ++r)
    for (int b : h.rates[r].blocks) h.rate_index[static_cast<size_t>(b)] = static_cast<int>(r);
}

// The outputs order without the discrete blocks, and without the constant blocks a
// workspace evaluates once (framework/model/workspace.h).
void order_continuous(HybridLayout& h, const Blocks& blocks, const ModelLayout& L) {
  for (int b : L.output_order) {
    if (h.rate_index[static_cast<size_t>(b)] >= 0) continue;
    const Block& block = *blocks[static_cast<size_t>(b)].block;
    if (block.sample_time().is_constant() && block.inputs().empty() && block.num_states() == 0)
      h.constant_blocks.push_back(b);
    else
      h.continuous_order.push_back(b);
  }
}

// The part of continuous_order that computes what `all_inputs` read (every input
// of these blocks) and what `outputs_of` output: backwards along the signals, every
// block whose outputs reach them through direct feedthrough (a block's outputs read
// only its feedthrough inputs).
std::vector<int> upstream_order(const HybridLayout& h, const Blocks& blocks, const ModelLayout& L,
                                const std::vector<int>& all_inputs, const std::vector<int>& outputs_of) {
  std::vector<char> needed(blocks.size(), 0);
  std::vector<int> stack;
  auto need_sources_of = [&](int b, bool every_input) {
    const Block& block = *blocks[static_cast<size_t>(b)].block;
    for (size_t i = 0; i < block.inputs().size(); ++i) {
      bool read = every_input;
      for (size_t o = 0; o < block.outputs_decl().size() && !read; ++o)
        read = block.feeds_through(static_cast<int>(o), static_cast<int>(i));
      if (!read) continue;
      const int gi = L.slots[static_cast<size_t>(b)].in_first + static_cast<int>(i);
      const int src = L.diagram_block_of_output(h.input_source[static_cast<size_t>(gi)]);
      if (!needed[static_cast<size_t>(src)]) needed[static_cast<size_t>(src)] = 1, stack.push_back(src);
    }
  };
  for (int b : all_inputs) needed[static_cast<size_t>(b)] = 1;
  for (int b : all_inputs) need_sources_of(b, true);
  for (int b : outputs_of)
    if (!needed[static_cast<size_t>(b)]) needed[static_cast<size_t>(b)] = 1, stack.push_back(b);
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    need_sources_of(b, false);
  }
  std::vector<int> order;
  for (int b : h.continuous_order)
    if (needed[static_cast<size_t>(b)]) order.push_back(b);
  return order;
}

// The surfaces read every input of their blocks. A row reads the logged outputs,
// checks the surfaces (framework/solvers/output_root_check.h) and may ask the modes
// (CompiledModel::modes_stale), which read every input of theirs.
void order_surfaces_and_rows(HybridLayout& h, const Diagram& d, const ModelLayout& L) {
  h.zc_order = upstream_order(h, d.blocks(), L, h.zc_blocks, {});
  std::vector<int> read_whole = h.zc_blocks;
  read_whole.insert(read_whole.end(), h.mode_blocks.begin(), h.mode_blocks.end());
  std::vector<int> logged;
  for (const auto& l : d.logs()) logged.push_back(l.signal.block);
  h.row_order = upstream_order(h, d.blocks(), L, read_whole, logged);
}

}  // namespace

void lay_out_hybrid(ModelLayout& L, const Diagram& d, std::vector<int> input_source) {
  const size_t nb = d.blocks().size();
  HybridLayout& h = L.hybrid;
  h = HybridLayout{};
  h.input_source = std::move(input_source);
  h.first.resize(nb);
  h.hybrid.assign(nb, 0);
  h.rate_index.assign(nb, -1);
  declare(h, d.blocks(), L);
  group_rates(h, d, L, signal_rates(d.blocks(), L));
  order_continuous(h, d.blocks(), L);
  order_surfaces_and_rows(h, d, L);
}

int ModelLayout::diagram_block_of_output(int global_output) const {
  // out_global_first is ascending: the block is the last one starting at or before it.
  auto it = std::upper_bound(out_global_first.begin(), out_global_first.end(), global_output);
  return static_cast<int>(it - out_global_first.begin()) - 1;
}

PortRef ModelLayout::output_port_of(int global_output) const {
  const int b = diagram_block_of_output(global_output);
  return PortRef{b, global_output - out_global_first[static_cast<size_t>(b)]};
}

}  // namespace blocksim
