// MatrixGain: y = K u, K a rows x cols matrix (Simulink's Gain, "Matrix(K*u)").
//   y[i] = sum_j K[i][j] u[j]
// Ports: in u (width cols), out y (width rows).
// Parameters: K [-] (vector, row-major, rows*cols values; "[1 2; 3 4]" is accepted),
//   rows [-] (integer >= 1; cols = size(K)/rows).
// Partials: dy[i]/du[j] = K[i][j] (only the nonzeros are written).
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class MatrixGain : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit MatrixGain(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  std::vector<double> k_;
  int rows_, cols_;
  InputPort u_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
