// Polynomial: y = p(u), elementwise, coefficients in descending powers like MATLAB's
// polyval, evaluated by Horner's rule:
//   y = c_0 u^n + c_1 u^(n-1) + ... + c_n
// Ports: in u (any width), out y (width of u).
// Parameters: coefficients [-] (vector, at least one).
// Partials: dy[i]/du[i] = p'(u[i]) = n c_0 u^(n-1) + ... + c_(n-1).
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class Polynomial : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Polynomial(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  std::vector<double> coefficients_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
