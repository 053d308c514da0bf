// A linear time-invariant model dx/dt = A x + B u, y = C x + D u with the names and
// units of its states, inputs and outputs, as the linearisation of a diagram at an
// operating point gives it (linearizer.h), and what is read off it: poles, the
// zeros of each input/output pair, the DC gain, the frequency response.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace blocksim::analysis {

struct Named {
  std::string name;
  std::string unit;
};

struct LinearModel {
  Eigen::MatrixXd A, B, C, D;
  std::vector<Named> states, inputs, outputs;
  // How the matrices were obtained: "analytic" (the chain rule over the blocks'
  // partials) or "central differences" (a block without partials, or algebraic loops).
  std::string method;
  std::string method_reason;  // why differences, "" for analytic
  double time = 0;             // the operating point's time
  bool loop_transfer = false;  // outputs are the loop transfer's (L = -y/u, sign applied)
  // The blocks that read a recorded past (TransportDelay, PneumaticLine, Memory...):
  // outside a run there is none, so each reads its initial value and is a constant
  // here (no e^(-s tau); docs/blocks.md, "History"). Their paths, in diagram order.
  std::vector<std::string> constant_history_blocks;
};

// Eigenvalues of A.
std::vector<std::complex<double>> poles(const LinearModel& m);

// Transmission zeros of the pair (input j, output i): the finite generalised
// eigenvalues of the Rosenbrock pencil ([A b; c d], [I 0; 0 0]), the s where
// [sI - A, -b; c, d] loses rank.
std::vector<std::complex<double>> zeros(const LinearModel& m, int output, int input);

// G(0) = D - C A^-1 B; an entry is +-inf where A is singular and the pair has a pole
// at 0 (an integrator), NaN where that cannot be told.
Eigen::MatrixXd dc_gain(const LinearModel& m);

// G(s) = C (sI - A)^-1 B + D at s (a direct complex LU solve per point).
Eigen::MatrixXcd transfer_at(const LinearModel& m, std::complex<double> s);

}  // namespace blocksim::analysis
