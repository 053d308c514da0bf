// StateSpace: a linear time-invariant system in state-space form (Simulink's State-Space).
//   dx/dt = A x + B u,    y = C x + D u,    x(t0) = x0
// A is n x n, B n x m, C p x n, D p x m, all row-major; "[0 1; -2 -3]" is accepted.
// n is found from A (it must be square), m from B, p from C; D = 0 (one value) means
// the p x m zero matrix, and then y does not depend on u directly.
// Ports: in u (width m), out y (width p; feeds through only when D != 0).
// States: x (width n, starts at x0; x0 = one value is used for every element).
// Parameters: A, B, C, D [-] (vectors, row-major), x0 [-].
// Partials: the matrices themselves, only their nonzeros (a sparse A gives a sparse
// Jacobian): dy/dx = C, dy/du = D, df/dx = A, df/du = B.
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class StateSpace : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit StateSpace(const Params& p);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void initialize(const Context& c) const override;

 private:
  // One nonzero of a matrix: row, column, value. Products walk these lists only.
  struct Entry {
    int row, col;
    double value;
  };
  static std::vector<Entry> nonzeros(const std::vector<double>& m, int cols);

  int n_, m_, p_;
  std::vector<Entry> a_, b_, c_, d_;
  std::vector<double> x0_;
  InputPort u_;
  OutputPort y_;
  State x_;
};

}  // namespace blocksim::blocks
