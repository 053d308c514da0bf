#include "framework/analysis/linear_model.h"

#include <cmath>
#include <limits>

namespace blocksim::analysis {

std::vector<std::complex<double>> poles(const LinearModel& m) {
  if (m.A.rows() == 0) return {};
  Eigen::EigenSolver<Eigen::MatrixXd> solver(m.A, false);
  const auto& values = solver.eigenvalues();
  return {values.data(), values.data() + values.size()};
}

std::vector<std::complex<double>> zeros(const LinearModel& m, int output, int input) {
  const Eigen::Index n = m.A.rows();
  Eigen::MatrixXd pencil_a(n + 1, n + 1), pencil_e = Eigen::MatrixXd::Zero(n + 1, n + 1);
  pencil_a << m.A, m.B.col(input), m.C.row(output), m.D(output, input);
  pencil_e.topLeftCorner(n, n).setIdentity();
  // Zeros of [sI - A, -b; c, d]: det(s E - P) = 0 with P = [A b; -c -d].
  pencil_a.bottomRows(1) *= -1;
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> solver(pencil_a, pencil_e, false);
  std::vector<std::complex<double>> out;
  const double scale = std::max(1.0, pencil_a.norm());
  for (Eigen::Index k = 0; k < solver.alphas().size(); ++k) {
    const double beta = solver.betas()(k);
    // An infinite eigenvalue (beta ~ 0) is no zero: the pencil's singular E.
    if (std::abs(beta) <= 1e-10 * scale) continue;
    const std::complex<double> z = solver.alphas()(k) / beta;
    if (std::abs(z) < 1e12 * scale) out.push_back(z);
  }
  return out;
}

Eigen::MatrixXd dc_gain(const LinearModel& m) {
  if (m.A.rows() == 0) return m.D;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(m.A);
  if (lu.isInvertible()) return m.D - m.C * lu.solve(m.B);
  // A pole at 0: G(s) ~ r/s near 0. Evaluate close to 0 to read its sign.
  const Eigen::MatrixXcd g = transfer_at(m, {1e-9, 0});
  Eigen::MatrixXd out(m.D.rows(), m.D.cols());
  for (Eigen::Index i = 0; i < out.rows(); ++i)
    for (Eigen::Index j = 0; j < out.cols(); ++j) {
      const double v = g(i, j).real();
      out(i, j) = std::abs(v) > 1e6 ? std::copysign(std::numeric_limits<double>::infinity(), v) : v;
    }
  return out;
}

Eigen::MatrixXcd transfer_at(const LinearModel& m, std::complex<double> s) {
  const Eigen::Index n = m.A.rows();
  if (n == 0) return m.D.cast<std::complex<double>>();
  Eigen::MatrixXcd sys = -m.A.cast<std::complex<double>>();
  sys.diagonal().array() += s;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(sys);
  return m.C.cast<std::complex<double>>() * lu.solve(m.B.cast<std::complex<double>>()) +
         m.D.cast<std::complex<double>>();
}

}  // namespace blocksim::analysis
