// The common body of MathFunction and Trigonometric: one scalar function (see
// scalar_function.h) applied elementwise to u, or to (u1, u2) for the two-argument
// ones, where a scalar u2 is applied to every element of u1.
//   y[i] = f(u[i])   or   y[i] = f(u1[i], u2[i or 0])
// Partials: the function's own, dy[i]/du[i] (and dy[i]/du2[i or 0]).
// Outside a function's domain (or where it overflows) y is not finite and the run
// fails there, its message naming the block, the function, the arguments and the
// time (why_not_finite).
#pragma once

#include "blocks/math/scalar_function.h"
#include "framework/block.h"
#include "framework/non_finite_reason.h"

namespace blocksim::blocks {

class ElementwiseFunction : public Block, public ExplainsNonFinite {
 public:
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  std::string check_widths(std::span<const int> input_widths) const override;
  // "log of u = -0.5 is outside its domain u > 0": the function, its arguments, its domain.
  std::string why_not_finite(const Context& c, OutputPort port, int element) const override;

 protected:
  explicit ElementwiseFunction(const ScalarFunction& f);
  const ScalarFunction& function() const { return f_; }
  bool binary() const { return f_.arity == 2; }
  double second(const Context& c, size_t i) const {
    auto b = c.in_vec(u2_);
    return b[b.size() == 1 ? 0 : i];
  }

  const ScalarFunction& f_;
  InputPort u_, u2_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
