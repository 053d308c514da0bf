// DiscreteTransferFunction: a causal rational transfer function in z, realised in
// direct form II (Simulink's Discrete Transfer Fcn).
//   Y(z)/U(z) = (b0 z^n + ... + bn) / (z^n + a1 z^(n-1) + ... + an)
//   (num, den in descending powers of z, normalised by den[0]; num padded with
//   leading zeros to the degree of den)
//   w[k] = u[k] - a1 w[k-1] - ... - an w[k-n],  y[k] = b0 w[k] + b1 w[k-1] + ... + bn w[k-n]
// Feeds through only when deg num = deg den (b0 != 0). Zero initial state.
// Ports: in u (scalar, at the block's rate), out y (scalar).
// Discrete states: w (width n = deg den: w[k-1] ... w[k-n]).
// Parameters: num [-] (vector), den [-] (vector, den[0] != 0, deg num <= deg den), Ts [s], offset [s].
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class DiscreteTransferFunction : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit DiscreteTransferFunction(const Params& p);
  void outputs(const Context& c) const override;
  void update(const Context& c) const override;

 private:
  double w_now(const Context& c) const;

  std::vector<double> a_;  // a1..an
  std::vector<double> b_;  // b0..bn
  InputPort u_;
  OutputPort y_;
  DiscreteState w_;
};

}  // namespace blocksim::blocks
