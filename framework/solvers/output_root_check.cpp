#include "framework/solvers/output_root_check.h"

#include <algorithm>

namespace blocksim {

void OutputRootCheck::start(std::vector<int> directions) {
  directions_ = std::move(directions);
  sign_.assign(directions_.size(), 0.0);
  g_mid_.assign(directions_.size(), 0.0);
  mid_found_.assign(directions_.size(), 0);
}

void OutputRootCheck::restart(const double* g) {
  std::fill(sign_.begin(), sign_.end(), 0.0);
  accept(g);
}

void OutputRootCheck::accept(const double* g) {
  for (size_t i = 0; i < sign_.size(); ++i)
    if (g[i] != 0) sign_[i] = g[i] > 0 ? 1.0 : -1.0;
}

bool OutputRootCheck::crossings(const double* g, int* found) const {
  bool any = false;
  for (size_t i = 0; i < sign_.size(); ++i) {
    int d = 0;
    if (sign_[i] < 0 && g[i] > 0) d = 1;
    else if (sign_[i] > 0 && g[i] < 0) d = -1;
    if (directions_[i] != 0 && d != directions_[i]) d = 0;
    found[i] = d;
    any = any || d != 0;
  }
  return any;
}

double OutputRootCheck::locate(double t_lo, double t_hi, double tol,
                               const std::function<void(double, double*)>& surfaces, int* found) {
  // Bisection keeps the invariant: no counted crossing at t_lo, some at t_hi. It is
  // rare (a crossing the steps did not see), so plain halving is fast enough.
  while (t_hi - t_lo > tol) {
    const double t_mid = 0.5 * (t_lo + t_hi);
    if (!(t_mid > t_lo && t_mid < t_hi)) break;
    surfaces(t_mid, g_mid_.data());
    if (crossings(g_mid_.data(), mid_found_.data())) {
      t_hi = t_mid;
      std::copy(mid_found_.begin(), mid_found_.end(), found);
    } else {
      t_lo = t_mid;
    }
  }
  return t_hi;
}

}  // namespace blocksim
