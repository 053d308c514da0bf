// Trigonometric: a trigonometric or hyperbolic function, elementwise (Simulink's
// Trigonometric Function): sin, cos, tan, asin, acos, atan, atan2(u1, u2), sinh,
// cosh, tanh, asinh, acosh, atanh. Angles in rad. Outside a function's domain
// (asin of |u| > 1, ...) the output is NaN, which stops the run naming this output.
// Ports: in u (any width), or u1, u2 for atan2 (u2 scalar or as wide as u1); out y.
// Parameters: function (text). Partials: the function's derivative.
#pragma once

#include "blocks/math/elementwise_function.h"

namespace blocksim::blocks {

class Trigonometric : public ElementwiseFunction {
 public:
  static void declare_params(ParamSchema& s);
  explicit Trigonometric(const Params& p);
};

}  // namespace blocksim::blocks
