#include "framework/model/compiled_model.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "framework/non_finite_reason.h"

namespace blocksim {

CompiledModel::CompiledModel(std::shared_ptr<const ModelLayout> layout, Diagram diagram)
    : layout_(std::move(layout)), L_(layout_.get()), diagram_(std::move(diagram)), ws_(*L_) {
  const auto& blocks = diagram_.blocks();
  slots_.reserve(blocks.size());
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = *blocks[b].block;
    const ModelLayout::Slot& s = L_->slots[b];
    slots_.push_back({&block, s.in_first, s.out_first, s.x_offset});
    for (const auto& st : block.states())
      for (int e = 0; e < st.width; ++e) {
        start_.nominals.push_back(st.nominal);
        start_.states.push_back(st.initial);
      }
    // Widths as laid out (framework/model/hybrid_layout.cpp).
    const HybridLayout& h = L_->hybrid;
    const HybridLayout::First& f = h.first[b];
    for (size_t k = 0; k < block.modes_decl().size(); ++k)
      start_.modes.insert(start_.modes.end(), static_cast<size_t>(h.mode_width[f.mode + k]),
                          block.modes_decl()[k].initial);
    for (size_t k = 0; k < block.discrete_states().size(); ++k)
      start_.discrete_states.insert(start_.discrete_states.end(), static_cast<size_t>(h.xd_width[f.xd + k]),
                                    block.discrete_states()[k].initial);
  }
  contexts_.reserve(blocks.size());  // never reallocated: the steps point into it
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Slot& s = slots_[b];
    contexts_.emplace_back(0.0, ws_.in_ptr_.data() + s.in_first, L_->in_width.data() + s.in_first,
                           ws_.out_ptr_.data() + s.out_first, L_->out_width.data() + s.out_first, nullptr,
                           nullptr, nullptr, ws_.view_of_[b]);
  }
  continuous_steps_ = steps_of(L_->hybrid.continuous_order);
  zc_steps_ = steps_of(L_->hybrid.zc_order);
  row_steps_ = steps_of(L_->hybrid.row_order);
  all_steps_ = steps_of(L_->output_order);
  state_steps_ = steps_of(L_->state_blocks);
  ws_.start(start_.modes, start_.discrete_states);
  ws_.clear_hits();
  evaluate_constant_blocks();
}

std::vector<CompiledModel::Step> CompiledModel::steps_of(const std::vector<int>& order) {
  std::vector<Step> steps;
  steps.reserve(order.size());
  for (int b : order) {
    const Slot& s = slots_[static_cast<size_t>(b)];
    steps.push_back({s.block, &contexts_[static_cast<size_t>(b)], s.x_offset, b});
  }
  return steps;
}

// A block of constant sample time (Constant) is left out of the evaluations: its
// outputs are computed here, once, and nothing writes them again (initial_states
// and settle_instant run the whole order, which gives the same values).
void CompiledModel::evaluate_constant_blocks() {
  ws_.blocks_write();
  for (int b : L_->hybrid.constant_blocks) {
    const Slot& s = slots_[static_cast<size_t>(b)];
    s.block->outputs(Context(0.0, ws_.in_ptr_.data() + s.in_first, L_->in_width.data() + s.in_first,
                             ws_.out_ptr_.data() + s.out_first, L_->out_width.data() + s.out_first, nullptr,
                             nullptr, nullptr, ws_.view_of_[static_cast<size_t>(b)]));
  }
}

std::vector<double> CompiledModel::initial_states(double t0, bool solve_loops) {
  std::vector<double> x = start_.states;
  ws_.start(start_.modes, start_.discrete_states);
  rows_compute_all_ = false;
  // Two passes: a block initialised from an input that itself comes from a block
  // initialised later in the same pass sees the settled value on the second pass.
  for (int pass = 0; pass < 2; ++pass) {
    initialize_pass(t0, x.data());
    // Algebraic loops solved at these states, so that the next pass initialises from
    // consistent values (IDA's initial condition then starts there).
    if (solve_loops && num_algebraic() > 0) settle_loops(t0, x.data());
  }
  start_conditionals(t0, x.data());
  ws_.clear_hits();
  return x;
}

void CompiledModel::initialize_pass(double t0, double* x) {
  ws_.blocks_write();
  std::vector<bool> evaluated(slots_.size(), false);
  for (int b : L_->output_order) {
    const Slot& s = slots_[static_cast<size_t>(b)];
    if (!evaluated[static_cast<size_t>(b)]) {
      // Inputs of this block that come before it in the order are computed; the
      // initialise hook runs before its last-needed outputs.
      s.block->initialize(context(s, t0, x, nullptr, x, Access::Initialize));
    }
    s.block->outputs(context(s, t0, x, nullptr));
    evaluated[static_cast<size_t>(b)] = true;
  }
  for (int b : L_->state_blocks)
    if (!evaluated[static_cast<size_t>(b)])
      slots_[static_cast<size_t>(b)].block->initialize(
          context(slots_[static_cast<size_t>(b)], t0, x, nullptr, x, Access::Initialize));
}

namespace {

// A large model's blocks do not fit in the cache, and each is a separate heap
// object: the evaluation loops would wait on a miss for every block. Fetching the
// object a few blocks ahead hides much of that (bench_scaling, 1000 actuators: a
// third to a half less CPU time).
constexpr size_t kPrefetchAhead = 4;
// A small model stays in the cache: there the prefetches are only extra work (a
// tenth of the evaluation loop's instructions for the 17 blocks of one actuator).
constexpr size_t kPrefetchFrom = 256;
// An evaluation reads the object's vtable pointer and the derived class's members,
// which start after the Block base (192 bytes of declarations the hooks never
// read): those lines, not the base's. And it moves the step's Context, a separate
// table. (bench_scaling, 1000 actuators, callgrind with a 1 MB last-level cache:
// these lines were most of the evaluation's misses.)
inline void prefetch_step(const Block* b, const Context* c) {
  const char* p = reinterpret_cast<const char*>(b);
  __builtin_prefetch(p);
  __builtin_prefetch(p + sizeof(Block));
  __builtin_prefetch(p + sizeof(Block) + 64);
  __builtin_prefetch(c);
}

// True when every value is finite: a double is inf or NaN exactly when its exponent
// bits are all ones, and then adding one unit of the exponent's lowest bit carries
// into the sign bit. Integer operations only, no compare and no early exit, so the
// compiler vectorises it: it runs on every right-hand side and almost never finds
// anything (the slow loops below then say where).
bool all_finite(const double* v, size_t n) {
  constexpr std::uint64_t exponent = 0x7ff0000000000000ULL;
  constexpr std::uint64_t exponent_lsb = 0x0010000000000000ULL;
  std::uint64_t carry = 0;
  for (size_t i = 0; i < n; ++i) carry |= (std::bit_cast<std::uint64_t>(v[i]) & exponent) + exponent_lsb;
  return (carry >> 63) == 0;
}

}  // namespace

namespace {

// What the block that wrote a non-finite output says of it (framework/non_finite_reason.h),
// as " (reason)", or "".
std::string reason_of(const Block& block, const Context& c, int port, int element) {
  const auto* explainer = dynamic_cast<const ExplainsNonFinite*>(&block);
  const std::string why = explainer ? explainer->why_not_finite(c, OutputPort{port}, element) : "";
  return why.empty() ? "" : " (" + why + ")";
}

}  // namespace

bool CompiledModel::compute_row_outputs(double t, const double* x) {
  // With loops the unknowns tie every signal together: all of them.
  if (num_algebraic() > 0 || rows_compute_all_ || ws_.outputs_hold(t, x)) return compute_outputs(t, x);
  if (ws_.row_outputs_hold(t, x)) return true;  // scanned when computed
  evaluate_outputs(t, x, row_steps_);
  // The signals outside the cone hold the values of the last right-hand side, which
  // scans only the derivatives. A non-finite one (an output that reaches no state)
  // is computed again here, with every output, and so are the rows after it: it is
  // reported at the first row where it is not finite, as when rows computed every
  // output.
  const std::vector<double>& signals = ws_.signals_;
  if (!all_finite(signals.data(), signals.size())) {
    rows_compute_all_ = true;
    return compute_outputs(t, x);
  }
  ws_.row_outputs_computed(t, x);
  return true;
}

bool CompiledModel::check_outputs(double t) {
  const std::vector<double>& signals = ws_.signals_;
  if (all_finite(signals.data(), signals.size())) return true;
  for (size_t i = 0; i < signals.size(); ++i) {
    if (std::isfinite(signals[i])) continue;
    // The block that wrote it may say why (a loop's guess slot has no writer).
    std::string why;
    const auto at = static_cast<int>(i);
    for (size_t b = 0; b < slots_.size() && why.empty(); ++b) {
      const int outputs = static_cast<int>(slots_[b].block->outputs_decl().size());
      for (int o = 0; o < outputs; ++o) {
        const auto g = static_cast<size_t>(L_->out_global_first[b] + o);
        if (at >= L_->out_offset[g] && at < L_->out_offset[g] + L_->out_width[g])
          why = reason_of(*slots_[b].block, contexts_[b], o, at - L_->out_offset[g]);
      }
    }
    ws_.note_non_finite(NonFinite{t, "output '" + L_->signal_names[i] + "'" + why, signals[i]});
    return false;
  }
  return true;
}

bool CompiledModel::compute_outputs(double t, const double* x) {
  if (ws_.outputs_hold(t, x)) {
    // Outputs a right-hand side computed, which scans only the derivatives.
    if (!memo_unchecked_) return true;
    if (!check_outputs(t)) return false;
    memo_unchecked_ = false;
    return true;
  }
  evaluate_outputs(t, x, continuous_steps_);
  if (!check_outputs(t)) return false;
  ws_.outputs_computed(t, x);
  memo_unchecked_ = false;
  return true;
}

void CompiledModel::evaluate_outputs(double t, const double* x, const std::vector<Step>& order) {
  ws_.blocks_write();  // a partial order, or one run for the modes, leaves other values
  // The flags are read through local pointers: the compiler must assume each
  // (virtual) block call could have changed the vectors' members.
  const char* follow = ws_.follow_.data();
  const char* skip = ws_.skip_.data();
  const char* dormant = ws_.dormant_.data();
  const bool prefetch = order.size() >= kPrefetchFrom;
  for (const Step *s = order.data(), *end = s + order.size(); s != end; ++s) {
    if (prefetch && static_cast<size_t>(end - s) > kPrefetchAhead)
      prefetch_step(s[kPrefetchAhead].block, s[kPrefetchAhead].context);
    if (skip[s->index] || dormant[s->index]) continue;
    Context& c = *s->context;
    c.place(t, x + s->x_offset, nullptr);
    if (follow[s->index]) s->block->update_modes(c.granting(Access::Modes));
    s->block->outputs(c);
  }
}

// Only the derivatives are scanned for a non-finite value: a non-finite output that
// reaches a state makes its derivative non-finite, and then every signal is scanned
// to name the output it came from. One that reaches no derivative (only a log or a
// surface) is found where it is read: by the row, or by the surfaces.
bool CompiledModel::compute_derivatives(double t, const double* x, double* dx) {
  if (!ws_.outputs_hold(t, x)) {
    evaluate_outputs(t, x, continuous_steps_);
    ws_.outputs_computed(t, x);
    memo_unchecked_ = true;
  }
  const int n = num_states();
  std::fill(dx, dx + n, 0.0);
  const bool prefetch = state_steps_.size() >= kPrefetchFrom;
  const char* dormant = ws_.dormant_.data();  // a sleeping subsystem's states freeze: dx = 0
  for (const Step *s = state_steps_.data(), *end = s + state_steps_.size(); s != end; ++s) {
    if (prefetch && static_cast<size_t>(end - s) > kPrefetchAhead)
      prefetch_step(s[kPrefetchAhead].block, s[kPrefetchAhead].context);
    if (dormant[s->index]) continue;
    Context& c = *s->context;
    c.place(t, x + s->x_offset, dx + s->x_offset);
    s->block->derivatives(c);
  }
  if (all_finite(dx, static_cast<size_t>(n))) return true;
  return check_outputs(t) && report_derivatives(t, dx);
}

bool CompiledModel::report_derivatives(double t, const double* dx) {
  const int n = num_states();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(dx[i])) {
      ws_.note_non_finite(NonFinite{t, "derivative of state '" + L_->state_names[static_cast<size_t>(i)] + "'", dx[i]});
      return false;
    }
  return true;
}

std::vector<double> CompiledModel::discontinuities(double t0, double t_end) const {
  std::vector<double> times;
  for (const auto& s : slots_) s.block->discontinuities(t0, t_end, times);
  const double eps = 1e-12 * std::max(1.0, std::abs(t_end));
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times) {
    if (!(t > t0 + eps && t < t_end - eps)) continue;
    if (out.empty() || t > out.back() + eps) out.push_back(t);
  }
  return out;
}

const double* CompiledModel::signal(PortRef output) const {
  return ws_.out_ptr_[static_cast<size_t>(L_->out_global_first[output.block] + output.port)];
}

int CompiledModel::signal_width(PortRef output) const {
  return L_->out_width[static_cast<size_t>(L_->out_global_first[output.block] + output.port)];
}

void CompiledModel::read_logs(double* row) const {
  const double* signals = ws_.signals_.data();
  const int* offsets = L_->log_offsets.data();
  for (size_t i = 0, n = L_->log_offsets.size(); i < n; ++i) row[i] = signals[offsets[i]];
}

}  // namespace blocksim
