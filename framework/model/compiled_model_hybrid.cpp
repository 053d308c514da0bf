// The hybrid part of CompiledModel: layout of modes, surfaces and discrete states,
// the rate check, and the operations the simulation loop runs at event instants.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/model/compiled_model.h"
#include "framework/error.h"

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

}  // namespace

void CompiledModel::link_hybrid(std::vector<int> input_source) {
  HybridLayout h;
  h.input_source = std::move(input_source);
  const auto& blocks = diagram_.blocks();
  const size_t nb = blocks.size();
  h.views.resize(nb);
  h.view_of.assign(nb, nullptr);
  h.rate_index.assign(nb, -1);
  h.follow.assign(nb, 0);
  h.skip.assign(nb, 0);
  h.suspended.assign(nb, 0);
  struct First {
    int mode = 0, zc = 0, xd = 0;
  };
  std::vector<First> first(nb);

  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    std::span<const int> widths(in_width_.data() + slots_[b].in_first, block.inputs().size());
    first[b] = {static_cast<int>(h.mode_at.size()), static_cast<int>(h.zc_at.size()),
                static_cast<int>(h.xd_at.size())};
    for (const auto& m : block.modes_decl()) {
      const int w = resolve(m.width, widths);
      h.mode_at.push_back(static_cast<int>(h.modes.size()));
      h.mode_width.push_back(w);
      h.mode_initial.insert(h.mode_initial.end(), static_cast<size_t>(w), m.initial);
      h.modes.insert(h.modes.end(), static_cast<size_t>(w), m.initial);
    }
    for (const auto& z : block.zero_crossings_decl()) {
      const int w = resolve(z.width, widths);
      h.zc_at.push_back(static_cast<int>(h.zc.size()));
      h.zc_width.push_back(w);
      for (int e = 0; e < w; ++e) {
        h.zc.push_back(0.0);
        h.crossed.push_back(0);
        h.zc_block.push_back(static_cast<int>(b));
        h.zc_name.push_back(w == 1 ? z.name : z.name + "[" + std::to_string(e + 1) + "]");
        h.zc_direction.push_back(static_cast<int>(z.direction));
      }
    }
    for (const auto& d : block.discrete_states()) {
      const int w = resolve(d.width, widths);
      h.xd_at.push_back(static_cast<int>(h.xd.size()));
      h.xd_width.push_back(w);
      h.xd_initial.insert(h.xd_initial.end(), static_cast<size_t>(w), d.initial);
      h.xd.insert(h.xd.end(), static_cast<size_t>(w), d.initial);
    }
    if (!block.modes_decl().empty()) h.mode_blocks.push_back(static_cast<int>(b));
    if (!block.zero_crossings_decl().empty()) h.zc_blocks.push_back(static_cast<int>(b));
  }
  h.xd_next = h.xd;
  // The buffers are final: point the views into them.
  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    if (!block.is_hybrid()) continue;
    HybridView& v = h.views[b];
    v.modes = h.modes.data();
    v.mode_at = h.mode_at.data() + first[b].mode;
    v.mode_width = h.mode_width.data() + first[b].mode;
    v.zc = h.zc.data();
    v.zc_at = h.zc_at.data() + first[b].zc;
    v.zc_width = h.zc_width.data() + first[b].zc;
    v.crossed = h.crossed.data();
    v.xd = h.xd.data();
    v.xd_next = h.xd_next.data();
    v.xd_at = h.xd_at.data() + first[b].xd;
    v.xd_width = h.xd_width.data() + first[b].xd;
    h.view_of[b] = &v;
  }

  // Rates: each block's declared or default sample time; inherited blocks take the
  // join of their inputs' rates, to a fixed point (the lattice is finite).
  std::vector<Rate> rate(nb);
  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    const SampleTime st = block.sample_time();
    if (st.is_discrete() && block.num_states() > 0)
      throw InputError(blocks[b].where, "block '" + blocks[b].path + "' (" + blocks[b].type +
                                            ") has a discrete sample time and continuous states");
    rate[b] = Rate::of(st);
  }
  auto source_block = [&](int global_input) {
    return diagram_block_of_output(h.input_source[static_cast<size_t>(global_input)]);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t b = 0; b < nb; ++b) {
      if (!blocks[b].block->sample_time().is_inherited()) continue;
      Rate r;
      for (size_t i = 0; i < blocks[b].block->inputs().size(); ++i)
        r = r.join(rate[static_cast<size_t>(source_block(slots_[b].in_first + static_cast<int>(i)))]);
      if (!(r == rate[b])) rate[b] = r, changed = true;
    }
  }
  for (size_t b = 0; b < nb; ++b) {
    const Block& block = *blocks[b].block;
    const SampleTime st = block.sample_time();
    if (!st.is_discrete()) continue;
    if (block.input_rates() == InputRates::Same)
      for (size_t i = 0; i < block.inputs().size(); ++i) {
        const int gi = slots_[b].in_first + static_cast<int>(i);
        const Rate& in = rate[static_cast<size_t>(source_block(gi))];
        if (in.kind == Rate::Constant || in.same_discrete(rate[b])) continue;
        std::ostringstream m;
        m << "input '" << blocks[b].path << "." << block.inputs()[i].name << "' of the discrete block '"
          << blocks[b].path << "' (" << blocks[b].type << ", sample time " << st.period << " s) comes from '"
          << diagram_.output_name(output_port_of(h.input_source[static_cast<size_t>(gi)])) << "', which is "
          << in.text() << "; rate transitions are explicit: sample it with a ZeroOrderHold or a RateTransition of "
          << "sample time " << st.period << " s";
        throw InputError(blocks[b].where, m.str());
      }
    auto it = std::find_if(h.rates.begin(), h.rates.end(), [&](const SampleRate& sr) {
      return Rate::same_time(sr.period, st.period) && Rate::same_time(sr.offset, st.offset);
    });
    if (it == h.rates.end()) it = h.rates.insert(h.rates.end(), SampleRate{st.period, st.offset, {}});
    it->blocks.push_back(static_cast<int>(b));
    h.rate_index[b] = static_cast<int>(it - h.rates.begin());
    h.discrete_blocks.push_back(static_cast<int>(b));
  }
  std::sort(h.rates.begin(), h.rates.end(), [](const SampleRate& a, const SampleRate& c) {
    return a.period < c.period || (a.period == c.period && a.offset < c.offset);
  });
  for (size_t r = 0; r < h.rates.size(); ++r)
    for (int b : h.rates[r].blocks) h.rate_index[static_cast<size_t>(b)] = static_cast<int>(r);
  // A block of constant sample time (Constant) is left out of the evaluations: its
  // outputs are computed here, once, and nothing writes them again (initial_states
  // and settle_instant run the whole order, which gives the same values).
  for (int b : output_order_) {
    if (h.rate_index[static_cast<size_t>(b)] >= 0) continue;
    const Slot& s = slots_[static_cast<size_t>(b)];
    if (s.block->sample_time().is_constant() && s.block->inputs().empty() && s.block->num_states() == 0)
      s.block->outputs(Context(0.0, in_ptr_.data() + s.in_first, in_width_.data() + s.in_first,
                               out_ptr_.data() + s.out_first, out_width_.data() + s.out_first, nullptr, nullptr,
                               nullptr, h.view_of[static_cast<size_t>(b)]));
    else
      h.continuous_order.push_back(b);
  }
  for (int b : h.discrete_blocks) h.skip[static_cast<size_t>(b)] = 1;
  {
    // Backwards from the blocks with surfaces: all of their inputs, then the
    // feedthrough inputs of every block found (its outputs are what is read).
    std::vector<char> needed(nb, 0);
    std::vector<int> stack;
    auto need_sources_of = [&](int b, bool all_inputs) {
      const Block& block = *blocks[static_cast<size_t>(b)].block;
      for (size_t i = 0; i < block.inputs().size(); ++i) {
        bool read = all_inputs;
        for (size_t o = 0; o < block.outputs_decl().size() && !read; ++o)
          read = block.feeds_through(static_cast<int>(o), static_cast<int>(i));
        if (!read) continue;
        const int src = source_block(slots_[static_cast<size_t>(b)].in_first + static_cast<int>(i));
        if (!needed[static_cast<size_t>(src)]) needed[static_cast<size_t>(src)] = 1, stack.push_back(src);
      }
    };
    for (int b : h.zc_blocks) needed[static_cast<size_t>(b)] = 1;
    for (int b : h.zc_blocks) need_sources_of(b, true);
    while (!stack.empty()) {
      const int b = stack.back();
      stack.pop_back();
      need_sources_of(b, false);
    }
    for (int b : h.continuous_order)
      if (needed[static_cast<size_t>(b)]) h.zc_order.push_back(b);
  }
  // Until a simulation loop takes charge of the events, modes follow their signals:
  // a caller that evaluates the model directly (a Jacobian pattern, a test) sees the
  // blocks as they would be without modes.
  h.detection = false;
  for (int b : h.mode_blocks) h.follow[static_cast<size_t>(b)] = 1;
  h.any_follow = !h.mode_blocks.empty();
  hybrid_ = std::move(h);
}

int CompiledModel::diagram_block_of_output(int global_output) const {
  // out_global_first_ is ascending: the block is the last one starting at or before it.
  auto it = std::upper_bound(out_global_first_.begin(), out_global_first_.end(), global_output);
  return static_cast<int>(it - out_global_first_.begin()) - 1;
}

PortRef CompiledModel::output_port_of(int global_output) const {
  const int b = diagram_block_of_output(global_output);
  return PortRef{b, global_output - out_global_first_[static_cast<size_t>(b)]};
}

bool CompiledModel::compute_zero_crossings(double t, const double* x, double* g) {
  // Only the outputs the surfaces read, unless every output is wanted here anyway
  // (the memo holds this point, or it is an output time, where the row is recorded
  // next) or the loops' unknowns tie the signals together.
  bool ok = true;
  if (outputs_memo_holds(t, x) || t == full_outputs_at_ || !loops_.guess.empty()) {
    ok = compute_outputs(t, x);
  } else {
    evaluate_outputs(t, x, hybrid_.zc_order);
    ok = check_outputs(t);
  }
  for (int b : hybrid_.zc_blocks) {
    const Slot& s = slots_[static_cast<size_t>(b)];
    s.block->zero_crossings(context(s, t, x, nullptr, nullptr, Access::ZeroCrossings));
  }
  const size_t n = hybrid_.zc.size();
  for (size_t i = 0; i < n; ++i)
    g[i] = hybrid_.suspended[static_cast<size_t>(hybrid_.zc_block[i])] ? 1.0 : hybrid_.zc[i];
  return ok;
}

void CompiledModel::set_zero_crossing_detection(bool on) {
  forget_outputs();
  hybrid_.detection = on;
  hybrid_.any_follow = false;
  for (int b : hybrid_.mode_blocks) {
    hybrid_.follow[static_cast<size_t>(b)] = !on || hybrid_.suspended[static_cast<size_t>(b)];
    hybrid_.any_follow = hybrid_.any_follow || hybrid_.follow[static_cast<size_t>(b)];
  }
}

void CompiledModel::suspend_zero_crossings(int block) {
  hybrid_.suspended[static_cast<size_t>(block)] = 1;
  set_zero_crossing_detection(hybrid_.detection);
}

void CompiledModel::set_hits(const std::vector<char>& hit) {
  forget_outputs();
  for (int b : hybrid_.discrete_blocks)
    hybrid_.skip[static_cast<size_t>(b)] = !hit[static_cast<size_t>(hybrid_.rate_index[static_cast<size_t>(b)])];
}

void CompiledModel::clear_hits() {
  forget_outputs();
  for (int b : hybrid_.discrete_blocks) hybrid_.skip[static_cast<size_t>(b)] = 1;
}

void CompiledModel::set_crossings(const std::vector<int>& directions) {
  forget_outputs();
  for (size_t i = 0; i < hybrid_.crossed.size(); ++i) hybrid_.crossed[i] = static_cast<signed char>(directions[i]);
}

void CompiledModel::clear_crossings() {
  forget_outputs();
  std::fill(hybrid_.crossed.begin(), hybrid_.crossed.end(), 0);
}

bool CompiledModel::update_modes(double t, const double* x) {
  forget_outputs();
  bool changed = false;
  std::vector<int>& modes = hybrid_.modes;
  for (int b : hybrid_.mode_blocks) {
    const Slot& s = slots_[static_cast<size_t>(b)];
    const HybridView& v = hybrid_.views[static_cast<size_t>(b)];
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
    evaluate_outputs(t, x, output_order_);
    if (!update_modes(t, x)) return true;
  }
  evaluate_outputs(t, x, output_order_);
  return false;
}

bool CompiledModel::apply_crossings(double t, double* x) {
  forget_outputs();
  const std::vector<double> before(x, x + num_states());
  for (int b : hybrid_.zc_blocks) {
    const Slot& s = slots_[static_cast<size_t>(b)];
    const HybridView& v = hybrid_.views[static_cast<size_t>(b)];
    const size_t n = s.block->zero_crossings_decl().size();
    const int lo = v.zc_at[0], hi = v.zc_at[n - 1] + v.zc_width[n - 1];
    if (std::all_of(hybrid_.crossed.begin() + lo, hybrid_.crossed.begin() + hi, [](signed char c) { return c == 0; }))
      continue;
    s.block->on_crossing(context(s, t, x, nullptr, x, Access::Crossing));
  }
  return !std::equal(before.begin(), before.end(), x);
}

bool CompiledModel::modes_stale(double t, const double* x) {
  HybridLayout& h = hybrid_;
  if (h.mode_blocks.empty()) return false;
  h.mode_scratch = h.modes;  // sized once: no allocation after the first call
  const bool changed = update_modes(t, x);
  std::copy(h.mode_scratch.begin(), h.mode_scratch.end(), h.modes.begin());
  return changed;
}

void CompiledModel::update_discrete(double t, const double* x) {
  forget_outputs();
  HybridLayout& h = hybrid_;
  std::copy(h.xd.begin(), h.xd.end(), h.xd_next.begin());
  bool any = false;
  for (int b : h.discrete_blocks) {
    if (h.skip[static_cast<size_t>(b)]) continue;
    const Slot& s = slots_[static_cast<size_t>(b)];
    s.block->update(context(s, t, x, nullptr, nullptr, Access::Update));
    any = true;
  }
  if (any) std::copy(h.xd_next.begin(), h.xd_next.end(), h.xd.begin());
}

}  // namespace blocksim
