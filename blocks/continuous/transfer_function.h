// TransferFunction: a proper rational transfer function, realised in controllable
// canonical form.
//   Y(s)/U(s) = (b0 s^n + ... + bn) / (s^n + a1 s^(n-1) + ... + an)
//   (num, den given in descending powers of s like MATLAB, normalised by den[0])
//   states x[i] = z^(i), i = 0..n-1, of the internal signal Z = U / den:
//     dx[i]/dt = x[i+1] (i < n-1),  dx[n-1]/dt = u - an x[0] - ... - a1 x[n-1]
//     y = b0 u + sum_i (b(n-i) - b0 a(n-i)) x[i]
// Ports: in u (scalar), out y (scalar; feeds through only when deg num = deg den).
// States: x (width n = deg den, zero at start, nominal 1).
// Parameters: num [-] (vector), den [-] (vector, den[0] != 0, deg num <= deg den).
// Partials: the realisation's matrices: dy/du = b0, dy/dx[i] = b(n-i) - b0 a(n-i),
//   d(dx[i]/dt)/dx[i+1] = 1, d(dx[n-1]/dt)/dx[i] = -a(n-i), d(dx[n-1]/dt)/du = 1.
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class TransferFunction : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit TransferFunction(const Params& p);
  // The same from coefficient vectors (ZeroPole expands its factors into these).
  TransferFunction(std::vector<double> num, const std::vector<double>& den);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void derivatives(const Context& c) const override;

 private:
  std::vector<double> a_;  // a_[i] multiplies x[i] in dx[n-1]/dt: a(n-i)
  std::vector<double> c_;  // c_[i] multiplies x[i] in y
  double d_;               // b0: direct feedthrough
  InputPort u_;
  OutputPort y_;
  State x_;
};

}  // namespace blocksim::blocks
