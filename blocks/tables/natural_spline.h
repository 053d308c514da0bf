// Natural cubic spline through (x_i, y_i): the C2 piecewise cubic with zero second
// derivative at both ends (Burden & Faires, Numerical Analysis, 9th ed., sec. 3.5,
// algorithm 3.4). On segment i, with h = x_{i+1} - x_i, t = (u - x_i)/h and M the
// second derivatives at the knots:
//   s(t) = (1-t) y_i + t y_{i+1} + h^2/6 [((1-t)^3 - (1-t)) M_i + (t^3 - t) M_{i+1}]
// M solves the tridiagonal system, for i = 1..n-2,
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
//       = 6 [(y_{i+1} - y_i)/h_i - (y_i - y_{i-1})/h_{i-1}],   M_0 = M_{n-1} = 0.
// Beyond the ends the spline continues along its end tangent: because M is zero
// there, that extension is still C2.
#pragma once

#include <span>
#include <vector>

namespace blocksim::blocks {

// The knots' second derivatives M (Thomas algorithm); x strictly increasing, n >= 2.
std::vector<double> natural_spline_moments(std::span<const double> x, std::span<const double> y);

struct ValueSlope {
  double value = 0;
  double slope = 0;  // d value / d t (not d u)
};

// s and ds/dt on segment i at local coordinate t (t outside [0, 1]: the end tangent
// for the first and last segment, the cubic otherwise).
ValueSlope natural_spline_at(std::span<const double> x, std::span<const double> y,
                             std::span<const double> moments, int i, double t);

}  // namespace blocksim::blocks
