// Simulator::process_instant and its steps: what happens at an event instant
// (the order is in framework/simulation/simulator.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/error.h"
#include "framework/simulation/simulator.h"

namespace blocksim {

// `root` when the solver stopped at a root; `first` at t0.
void Simulator::process_instant(double t, bool root, bool first) {
  // At a stop the solver did not locate, a surface may have jumped across zero.
  const bool jumps = detect_ && !root && !first;
  if (history_) history_->instant_starts(t);
  if (jumps)
    model_.compute_zero_crossings(std::nextafter(t, -std::numeric_limits<double>::infinity()), x_.data(),
                                  g_before_.data());
  take_hits(t);
  if (root) take_roots();
  settle(t);
  if (jumps) crossings_across(t);
  if ((root || (detect_ && !first)) && log_crossings(t)) {
    model_.apply_crossings(t, x_.data());
    settle(t);
  }
  if (detect_) resolve_zero_surfaces(t);
  if (model_.switch_conditionals(t, x_.data(), first)) settle(t);
  model_.update_discrete(t, x_.data());
  model_.clear_crossings();
  model_.clear_hits();
  model_.clear_non_finite();
  if (!model_.compute_outputs(t, x_.data())) throw SolverError(t, non_finite_message(*model_.non_finite()));
  if (history_) history_->instant_ends(t, x_.data());
}

void Simulator::take_hits(double t) {
  if (!clock_.take(t, eps_, hits_)) return;
  model_.set_hits(hits_);
  ++r_.sample_hits;
}

void Simulator::take_roots() {
  const std::vector<int>& found = solver_->roots_found();
  for (int i = 0; i < nz_; ++i) directions_[static_cast<size_t>(i)] = found[static_cast<size_t>(i)];
  model_.set_crossings(directions_);
}

// The surfaces that changed sign from just before t to now, in their declared directions.
void Simulator::crossings_across(double t) {
  model_.compute_zero_crossings(t, x_.data(), g_after_.data());
  for (size_t i = 0; i < g_after_.size(); ++i) {
    const double a = g_before_[i], b = g_after_[i];
    int d = a < 0 && b >= 0 ? 1 : a > 0 && b <= 0 ? -1 : 0;
    const int want = model_.zero_crossing_directions()[i];
    if (want != 0 && d != want) d = 0;
    directions_[i] = d;
  }
  model_.set_crossings(directions_);
}

void Simulator::settle(double t) {
  if (model_.settle_instant(t, x_.data(), kMaxSweeps) || warned_unsettled_) return;
  std::ostringstream w;
  w << "modes did not settle within " << kMaxSweeps << " sweeps at t = " << t;
  r_.warnings.push_back(w.str());
  warned_unsettled_ = true;
}

// The crossings in directions_: logged, counted for the chattering guard. True if any.
bool Simulator::log_crossings(double t) {
  bool any = false;
  int last_block = -1;
  for (int i = 0; i < nz_; ++i) {
    const int d = directions_[static_cast<size_t>(i)];
    if (d == 0) continue;
    any = true;
    const int b = model_.zero_crossing_block(i);
    r_.events.push_back({t, model_.block_path(b), model_.zero_crossing_name(i), d});
    if (b == last_block) continue;  // one count per block and instant
    last_block = b;
    count_crossing(b, t);
  }
  return any;
}

void Simulator::count_crossing(int b, double t) {
  Chatter& c = chatter_[static_cast<size_t>(b)];
  c.count = t - c.last <= o_.chatter_interval ? c.count + 1 : 1;
  c.last = t;
  if (c.count < o_.max_consecutive_crossings) return;
  model_.suspend_zero_crossings(b);
  std::ostringstream w;
  w << "zero-crossing detection of '" << model_.block_path(b) << "' suspended at t = " << t << " after " << c.count
    << " consecutive crossings, each within " << o_.chatter_interval
    << " s of the previous one (chattering); its modes now follow its signals";
  r_.warnings.push_back(w.str());
  c.count = 0;
}

// A surface that is exactly zero at a restart: the solver takes the side it moves to
// as its sign and never reports it leaving zero (CVODE probes a tiny step ahead), so
// the mode must already be that side's (a valve starting closed at u = 0 with u about
// to rise). The side: the surface a short step ahead along the derivatives, modes held.
void Simulator::resolve_zero_surfaces(double t) {
  model_.compute_zero_crossings(t, x_.data(), g_after_.data());
  zero_at_restart_ = std::any_of(g_after_.begin(), g_after_.end(), [](double g) { return g == 0; });
  if (!zero_at_restart_) return;
  const double delta = std::min(1e-9 * std::max(1.0, std::abs(t)), 0.5 * (next_stop() - t));
  if (!(delta > 0) || model_.num_states() == 0) return;
  const size_t n = static_cast<size_t>(model_.num_states());
  dx_probe_.resize(n);
  x_probe_.resize(n);
  model_.compute_derivatives(t, x_.data(), dx_probe_.data());
  for (size_t i = 0; i < n; ++i) x_probe_[i] = x_[i] + delta * dx_probe_[i];
  model_.compute_zero_crossings(t + delta, x_probe_.data(), g_probe_.data());
  model_.clear_non_finite();
  for (size_t i = 0; i < g_after_.size(); ++i)
    directions_[i] = g_after_[i] == 0 && g_probe_[i] != 0 ? (g_probe_[i] > 0 ? 1 : -1) : 0;
  model_.set_crossings(directions_);
  settle(t);  // also brings the signals back to (t, x)
}

}  // namespace blocksim
