// ZeroPole: a transfer function given by its zeros, poles and gain (Simulink's Zero-Pole).
//   H(s) = K (s - z_1)...(s - z_m) / ((s - p_1)...(s - p_n)),   m <= n
// Complex zeros and poles come in conjugate pairs: the real parts in zeros/poles,
// the imaginary parts in zeros_imag/poles_imag (empty: all real). The factors are
// multiplied out into real coefficients and realised as TransferFunction does
// (controllable canonical form, zero initial state).
// Ports: in u (scalar), out y (scalar; feeds through only when m = n).
// States: x (width n). Parameters: zeros [rad/s], poles [rad/s], zeros_imag,
// poles_imag [rad/s] (vectors), K [-].
// Partials: those of the realisation (transfer_function.h).
#pragma once

#include <vector>

#include "blocks/continuous/transfer_function.h"

namespace blocksim::blocks {

class ZeroPole : public TransferFunction {
 public:
  static void declare_params(ParamSchema& s);
  explicit ZeroPole(const Params& p);

  // Coefficients of prod (s - r_k), descending powers: real when the roots come in
  // conjugate pairs (ParamError naming `param` otherwise).
  static std::vector<double> expand_roots(const std::vector<double>& re, const std::vector<double>& im,
                                          const std::string& param);
};

}  // namespace blocksim::blocks
