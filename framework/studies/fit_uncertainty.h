// The uncertainty of a least-squares estimate from the Jacobian of its residuals at
// the optimum (the linearised, Gauss-Newton approximation; Bates & Watts, "Nonlinear
// Regression Analysis and Its Applications", 1988, ch. 2):
//
//     s^2 = sum r_i^2 / (m - n)                     residual variance, m residuals, n parameters
//     Cov = s^2 (J^T J)^-1                          covariance of the estimates
//     se_j = sqrt(Cov_jj),   corr_jk = Cov_jk / (se_j se_k)
//
// (J^T J)^-1 is formed from the singular value decomposition of the column-scaled
// Jacobian Js = J D^-1, D = diag(|J_j|) (each column scaled to unit length, so the
// test below does not depend on the parameters' units): Cov = s^2 D^-1 V S^-2 V^T D^-1.
//
// Identifiability: a singular value of Js below `weak_ratio` times the largest is a
// direction in parameter space the data barely see; every parameter with a component
// above `weak_component` in such a direction is flagged, as is one whose column is
// zero (the residuals do not depend on it). Two parameters that only appear as their
// product give two equal scaled columns, hence a zero singular value along
// (1, -1)/sqrt(2). A flagged parameter's standard error is infinite or huge: the data
// fix only a combination of it with the others.
#pragma once

#include <string>
#include <vector>

namespace blocksim {

struct WeakDirection {
  double singular_value = 0;           // of the scaled Jacobian, relative to the largest
  std::vector<double> components;      // per parameter, unit vector in the scaled space
};

struct FitUncertainty {
  int residuals = 0, parameters = 0;
  double residual_variance = 0;               // s^2; NaN when m <= n
  std::vector<double> standard_errors;        // infinity where not determined
  std::vector<std::vector<double>> correlation;  // n x n; NaN where a standard error is infinite
  std::vector<double> singular_values;        // of the scaled Jacobian, descending, relative to the largest
  std::vector<bool> unidentifiable;
  std::vector<WeakDirection> weak_directions;
};

struct IdentifiabilityThresholds {
  double weak_ratio = 1e-2;
  double weak_component = 0.2;
};

// J is m x n, row-major (residual i, parameter j at i*n + j); r the m residuals.
FitUncertainty fit_uncertainty(const std::vector<double>& jacobian, const std::vector<double>& residuals, int n,
                               const IdentifiabilityThresholds& thresholds = {});

}  // namespace blocksim
