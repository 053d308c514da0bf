// CompiledModel's algebraic loops: the unknowns of the torn signals, the DAE residual
// IDA integrates, and a Newton solve of the loops at fixed states (initial values, and
// the outputs at each output time, so that logged values satisfy the loop equations
// to rounding rather than to the solver's tolerance).
#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/model/compiled_model.h"
#include "framework/text.h"

namespace blocksim {

std::string AlgebraicLoop::describe() const {
  return "algebraic loop through " + join(ports) + " (tearing " + join(tearing) + ")";
}

bool CompiledModel::compute_residual(double t, const double* x, const double* z, double* dx, double* rz) {
  set_algebraic(z);
  const bool ok = compute_derivatives(t, x, dx);
  const double* signals = ws_.signals_.data();
  const int* computed = L_->loops.computed.data();
  for (size_t k = 0, n = L_->loops.guess.size(); k < n; ++k) rz[k] = signals[computed[k]] - z[k];
  return ok;
}

namespace {

// Solves A dx = b in place (A n x n, row-major, overwritten; b becomes x) by Gaussian
// elimination with partial pivoting. False when a pivot is negligible.
bool lu_solve(int n, double* a, double* b) {
  double scale = 0;
  for (int i = 0; i < n * n; ++i) scale = std::max(scale, std::abs(a[i]));
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[p * n + c])) p = r;
    if (std::abs(a[p * n + c]) <= 1e-13 * scale) return false;
    if (p != c) {
      for (int k = 0; k < n; ++k) std::swap(a[p * n + k], a[c * n + k]);
      std::swap(b[p], b[c]);
    }
    for (int r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      if (f == 0) continue;
      for (int k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < n; ++k) s -= a[r * n + k] * b[k];
    b[r] = s / a[r * n + r];
  }
  return true;
}

}  // namespace

bool CompiledModel::settle_loops(double t, const double* x) {
  const int n = num_algebraic();
  if (n == 0) return compute_outputs(t, x);
  // |g(z) - z| below this, relative to 1 + |z|: near rounding for the usual signals.
  constexpr double kTolerance = 1e-13;
  constexpr int kMaxIterations = 30;
  // Allocated at the first solve, not at compile time: `check` never needs it.
  ws_.loop_scratch_.resize(static_cast<size_t>(n) * static_cast<size_t>(n + 6));
  double* J = ws_.loop_scratch_.data();  // row-major n x n
  double* r = J + n * n;
  double* z0 = r + n;
  double* z = z0 + n;
  double* dz = z + n;
  double* zt = dz + n;
  double* rt = zt + n;  // scratch holds n * (n + 6)
  const bool had_non_finite = ws_.non_finite().has_value();
  const double* signals = ws_.signals_.data();
  const int* computed = L_->loops.computed.data();

  auto residual = [&](const double* zz, double* out) {
    set_algebraic(zz);
    bool ok = compute_outputs(t, x);
    for (int k = 0; k < n; ++k) {
      out[k] = signals[computed[k]] - zz[k];
      ok &= std::isfinite(out[k]);
    }
    return ok;
  };
  auto size = [&](const double* rr, const double* zz) {
    double m = 0;
    for (int k = 0; k < n; ++k) m = std::max(m, std::abs(rr[k]) / (1 + std::abs(zz[k])));
    return m;
  };

  get_algebraic(z0);
  std::copy(z0, z0 + n, z);
  bool ok = residual(z, r);
  double norm = ok ? size(r, z) : std::numeric_limits<double>::infinity();
  bool converged = ok && norm <= kTolerance;
  for (int it = 0; it < kMaxIterations && ok && !converged; ++it) {
    // Forward-difference Jacobian of r(z) = g(z) - z, column by column.
    for (int j = 0; j < n && ok; ++j) {
      const double zj = z[j];
      const double h = 1e-7 * std::max(1.0, std::abs(zj));
      z[j] = zj + h;
      ok = residual(z, rt);
      z[j] = zj;
      for (int k = 0; k < n; ++k) J[k * n + j] = (rt[k] - r[k]) / h;
    }
    for (int k = 0; k < n; ++k) dz[k] = -r[k];
    if (!ok || !lu_solve(n, J, dz)) break;
    // Damped step: halve it until the residual shrinks.
    bool improved = false;
    for (double lambda = 1; lambda > 1e-6 && !improved; lambda /= 2) {
      for (int k = 0; k < n; ++k) zt[k] = z[k] + lambda * dz[k];
      if (residual(zt, rt) && size(rt, zt) < norm) {
        improved = true;
        std::copy(zt, zt + n, z);
        std::copy(rt, rt + n, r);
        norm = size(r, z);
      }
    }
    if (!improved) break;
    converged = norm <= kTolerance;
  }
  // Not converged: the best point found still beats the start (norm only shrinks).
  set_algebraic(z);
  const bool finite = compute_outputs(t, x);
  // A trial point's non-finite value is no failure when the point kept is finite.
  if (!had_non_finite && finite) ws_.clear_non_finite();
  return converged && finite;
}

}  // namespace blocksim
