#include "framework/studies/fit_uncertainty.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace blocksim {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The parameters flagged by the weak directions and the zero columns.
void flag_unidentifiable(FitUncertainty& u, const Eigen::VectorXd& norms, const Eigen::VectorXd& s,
                         const Eigen::MatrixXd& V, const IdentifiabilityThresholds& th) {
  const int n = static_cast<int>(norms.size());
  u.unidentifiable.assign(static_cast<size_t>(n), false);
  for (int j = 0; j < n; ++j)
    if (norms[j] == 0) u.unidentifiable[static_cast<size_t>(j)] = true;
  const double largest = s.size() > 0 ? s[0] : 0;
  for (int k = 0; k < s.size(); ++k) {
    double relative = largest > 0 ? s[k] / largest : 0;
    u.singular_values.push_back(relative);
    if (relative >= th.weak_ratio) continue;
    WeakDirection w;
    w.singular_value = relative;
    for (int j = 0; j < n; ++j) {
      w.components.push_back(V(j, k));
      if (std::abs(V(j, k)) > th.weak_component) u.unidentifiable[static_cast<size_t>(j)] = true;
    }
    u.weak_directions.push_back(std::move(w));
  }
}

}  // namespace

FitUncertainty fit_uncertainty(const std::vector<double>& jacobian, const std::vector<double>& residuals, int n,
                               const IdentifiabilityThresholds& th) {
  const int m = static_cast<int>(residuals.size());
  if (n <= 0 || jacobian.size() != static_cast<size_t>(m) * static_cast<size_t>(n))
    throw std::invalid_argument("fit_uncertainty: the Jacobian must be residuals x parameters");
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jacobian.data(), m, n);
  Eigen::Map<const Eigen::VectorXd> r(residuals.data(), m);
  FitUncertainty u;
  u.residuals = m;
  u.parameters = n;
  u.residual_variance = m > n ? r.squaredNorm() / (m - n) : std::numeric_limits<double>::quiet_NaN();

  Eigen::VectorXd norms = J.colwise().norm().transpose();
  Eigen::VectorXd inverse_norms = norms.unaryExpr([](double c) { return c > 0 ? 1.0 / c : 0.0; });
  Eigen::MatrixXd scaled = J * inverse_norms.asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  const Eigen::MatrixXd V = svd.matrixV();
  flag_unidentifiable(u, norms, s, V, th);

  // (Js^T Js)^-1 = V S^-2 V^T; a zero singular value makes the directions along it infinite.
  const double tiny = (s.size() > 0 ? s[0] : 0) * 1e-14;
  Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(n, n);
  std::vector<bool> infinite(static_cast<size_t>(n), false);
  for (int k = 0; k < n; ++k) {
    if (k >= s.size() || s[k] <= tiny) {
      for (int j = 0; j < n; ++j)
        if (std::abs(V(j, k)) > 1e-12) infinite[static_cast<size_t>(j)] = true;
      continue;
    }
    inverse += V.col(k) * V.col(k).transpose() / (s[k] * s[k]);
  }
  const double s2 = u.residual_variance;
  Eigen::MatrixXd cov = s2 * inverse_norms.asDiagonal() * inverse * inverse_norms.asDiagonal();
  u.correlation.assign(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(n), std::nan("")));
  for (int j = 0; j < n; ++j) {
    bool unknown = infinite[static_cast<size_t>(j)] || norms[j] == 0;
    u.standard_errors.push_back(unknown ? kInfinity : std::sqrt(cov(j, j)));
  }
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) {
      double sj = u.standard_errors[static_cast<size_t>(j)], sk = u.standard_errors[static_cast<size_t>(k)];
      if (std::isfinite(sj) && std::isfinite(sk) && sj > 0 && sk > 0)
        u.correlation[static_cast<size_t>(j)][static_cast<size_t>(k)] = cov(j, k) / (sj * sk);
    }
  return u;
}

}  // namespace blocksim
