#include "framework/compiled_model.h"

#include <algorithm>
#include <cmath>

namespace blocksim {

std::vector<double> CompiledModel::initial_states(double t0) {
  std::vector<double> x = state_initial_;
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
        s.block->initialize(context(s, t0, x.data(), nullptr, x.data()));
      }
      s.block->outputs(context(s, t0, x.data(), nullptr));
      evaluated[b] = true;
    }
    for (int b : state_blocks_)
      if (!evaluated[b]) slots_[b].block->initialize(context(slots_[b], t0, x.data(), nullptr, x.data()));
  }
  return x;
}

bool CompiledModel::check_outputs(double t) {
  for (size_t i = 0; i < signals_.size(); ++i)
    if (!std::isfinite(signals_[i])) {
      if (!non_finite_) non_finite_ = NonFinite{t, "output '" + signal_names_[i] + "'", signals_[i]};
      return false;
    }
  return true;
}

bool CompiledModel::compute_outputs(double t, const double* x) {
  for (int b : output_order_) {
    const Slot& s = slots_[b];
    s.block->outputs(context(s, t, x, nullptr));
  }
  return check_outputs(t);
}

bool CompiledModel::compute_derivatives(double t, const double* x, double* dx) {
  bool ok = compute_outputs(t, x);
  std::fill(dx, dx + num_states(), 0.0);
  for (int b : state_blocks_) {
    const Slot& s = slots_[b];
    s.block->derivatives(context(s, t, x, dx));
  }
  if (!ok) return false;
  for (int i = 0; i < num_states(); ++i)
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
  for (size_t i = 0; i < log_offsets_.size(); ++i) row[i] = signals_[log_offsets_[i]];
}

}  // namespace blocksim
