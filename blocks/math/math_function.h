// MathFunction: a mathematical function, elementwise (Simulink's Math Function):
//   exp, log (natural), log10, sqrt, square, reciprocal          y = f(u)
//   pow (u1^u2), hypot (sqrt(u1^2 + u2^2)), mod, rem             y = f(u1, u2)
//   mod(u1, u2) = u1 - floor(u1/u2) u2  (sign of u2, MATLAB's mod)
//   rem(u1, u2) = u1 - trunc(u1/u2) u2  (sign of u1, MATLAB's rem, C's fmod)
// mod and rem jump where u1/u2 crosses a whole number: the quotient q is a mode
// (width of u1), y = u1 - q u2 between events, and the surfaces "quotient_low" and
// "quotient_high" are w - lo(q) and w - hi(q), w = u1/u2, with [lo, hi] = [q, q+1]
// for mod; for rem [q, q+1] if q > 0, [q-1, q] if q < 0, [-1, 1] if q = 0. At a
// crossing of the whole number k in direction d, q = quotient(k + d/2): absolute,
// so update_modes is idempotent.
// Domain errors, decided per function: outside its domain a function's result is
// an error, never a NaN or inf passed on to the diagram: log and log10 of u <= 0,
// sqrt of u < 0, reciprocal of 0, pow of a negative base to a fractional power or
// of 0 to a negative one, mod and rem by 0, and exp, square, pow where the result
// overflows. The output is then not finite and the run fails at that time (exit 3)
// with "non-finite output 'f.y' (log of u = -0.5 is outside its domain u > 0) = nan
// at t = 1.2": the block, the function, the argument and the time. IEEE results are
// kept where they are finite: pow(0, 0) = 1, pow of a negative base to a whole power,
// sqrt(-0) = -0. (A trial step of the solver that leaves the domain is retried with a
// shorter step first: only a solution that leaves it fails.)
// Ports: in u, or u1, u2 (u2 scalar or as wide as u1); out y (width of u / u1).
// Parameters: function (text). Partials: the function's; mod/rem dy/du1 = 1, dy/du2 = -q.
#pragma once

#include "blocks/math/elementwise_function.h"

namespace blocksim::blocks {

class MathFunction : public ElementwiseFunction {
 public:
  static void declare_params(ParamSchema& s);
  explicit MathFunction(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  double quotient(double w) const;  // floor (mod) or trunc (rem)
  void bounds(int q, double& lo, double& hi) const;

  bool quotient_mode_ = false;  // mod or rem
  bool truncate_ = false;       // rem
  ZeroCrossing low_, high_;
  Mode q_;
};

}  // namespace blocksim::blocks
