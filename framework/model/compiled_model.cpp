#include "framework/model/compiled_model.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace blocksim {

std::vector<double> CompiledModel::initial_states(double t0, bool solve_loops) {
  forget_outputs();
  std::vector<double> x = state_initial_;
  HybridLayout& h = hybrid_;
  h.modes = h.mode_initial;
  h.xd = h.xd_initial;
  std::fill(h.crossed.begin(), h.crossed.end(), 0);
  std::fill(h.suspended.begin(), h.suspended.end(), 0);
  set_zero_crossing_detection(h.detection);
  // Every discrete block is evaluated here: its outputs before its first hit.
  for (int b : h.discrete_blocks) h.skip[b] = 0;
  std::vector<bool> evaluated(slots_.size(), false);
  // Two passes: a block initialised from an input that itself comes from a block
  // initialised later in the same pass sees the settled value on the second pass.
  for (int pass = 0; pass < 2; ++pass) {
    std::fill(evaluated.begin(), evaluated.end(), false);
    for (int b : output_order_) {
      const Slot& s = slots_[b];
      if (!evaluated[b]) {
        // Inputs of this block that come before it in the order are computed; the
        // initialise hook runs before its last-needed outputs.
        s.block->initialize(context(s, t0, x.data(), nullptr, x.data(), Access::Initialize));
      }
      s.block->outputs(context(s, t0, x.data(), nullptr));
      evaluated[b] = true;
    }
    for (int b : state_blocks_)
      if (!evaluated[b])
        slots_[b].block->initialize(context(slots_[b], t0, x.data(), nullptr, x.data(), Access::Initialize));
    // Algebraic loops solved at these states, so that the next pass initialises from
    // consistent values (IDA's initial condition then starts there).
    if (solve_loops && num_algebraic() > 0) settle_loops(t0, x.data());
  }
  clear_hits();
  return x;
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
inline void prefetch_block(const Block* b) {
  const char* p = reinterpret_cast<const char*>(b);
  __builtin_prefetch(p);
  __builtin_prefetch(p + 64);
  __builtin_prefetch(p + 128);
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

bool CompiledModel::check_outputs(double t) {
  if (all_finite(signals_.data(), signals_.size())) return true;
  for (size_t i = 0; i < signals_.size(); ++i)
    if (!std::isfinite(signals_[i])) {
      if (!non_finite_) non_finite_ = NonFinite{t, "output '" + signal_names_[i] + "'", signals_[i]};
      return false;
    }
  return true;
}

bool CompiledModel::compute_outputs(double t, const double* x) {
  if (outputs_memo_holds(t, x)) return true;
  evaluate_outputs(t, x, hybrid_.continuous_order);
  if (!check_outputs(t)) return false;
  if (!hybrid_.any_follow && loops_.guess.empty()) {
    memo_.valid = true;
    memo_.t = t;
    std::copy(x, x + memo_.x.size(), memo_.x.data());
  }
  return true;
}

void CompiledModel::evaluate_outputs(double t, const double* x, const std::vector<int>& order) {
  forget_outputs();  // a partial order, or one run for the modes, leaves other values
  // The tables are read once per evaluation, not once per block: the compiler must
  // assume each (virtual) block call could have changed the vectors' members.
  const Slot* slots = slots_.data();
  const double* const* in = in_ptr_.data();
  const int* in_w = in_width_.data();
  double* const* out = out_ptr_.data();
  const int* out_w = out_width_.data();
  const HybridView* const* views = hybrid_.view_of.data();
  const char* follow = hybrid_.follow.data();
  const char* skip = hybrid_.skip.data();
  const bool prefetch = order.size() >= kPrefetchFrom;
  for (const int* b = order.data(), *end = b + order.size(); b != end; ++b) {
    if (prefetch && static_cast<size_t>(end - b) > kPrefetchAhead) prefetch_block(slots[b[kPrefetchAhead]].block);
    if (skip[*b]) continue;
    const Slot& s = slots[*b];
    if (follow[*b])
      s.block->update_modes(Context(t, in + s.in_first, in_w + s.in_first, out + s.out_first,
                                    out_w + s.out_first, x + s.x_offset, nullptr, nullptr,
                                    views[*b], Access::Modes));
    s.block->outputs(Context(t, in + s.in_first, in_w + s.in_first, out + s.out_first,
                             out_w + s.out_first, x + s.x_offset, nullptr, nullptr, views[*b]));
  }
}

bool CompiledModel::compute_derivatives(double t, const double* x, double* dx) {
  const bool ok = compute_outputs(t, x);
  const int n = num_states();
  std::fill(dx, dx + n, 0.0);
  const Slot* slots = slots_.data();
  const double* const* in = in_ptr_.data();
  const int* in_w = in_width_.data();
  double* const* out = out_ptr_.data();
  const int* out_w = out_width_.data();
  const HybridView* const* views = hybrid_.view_of.data();
  const bool prefetch = state_blocks_.size() >= kPrefetchFrom;
  for (const int* b = state_blocks_.data(), *end = b + state_blocks_.size(); b != end; ++b) {
    if (prefetch && static_cast<size_t>(end - b) > kPrefetchAhead) prefetch_block(slots[b[kPrefetchAhead]].block);
    const Slot& s = slots[*b];
    s.block->derivatives(Context(t, in + s.in_first, in_w + s.in_first, out + s.out_first,
                                 out_w + s.out_first, x + s.x_offset, dx + s.x_offset, nullptr,
                                 views[*b]));
  }
  if (!ok) return false;
  if (all_finite(dx, static_cast<size_t>(n))) return true;
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(dx[i])) {
      if (!non_finite_)
        non_finite_ = NonFinite{t, "derivative of state '" + state_names_[i] + "'", dx[i]};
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
  return out_ptr_[out_global_first_[output.block] + output.port];
}

int CompiledModel::signal_width(PortRef output) const {
  return out_width_[out_global_first_[output.block] + output.port];
}

void CompiledModel::read_logs(double* row) const {
  const double* signals = signals_.data();
  const int* offsets = log_offsets_.data();
  for (size_t i = 0, n = log_offsets_.size(); i < n; ++i) row[i] = signals[offsets[i]];
}

}  // namespace blocksim
