// Derivative: filtered time derivative of its input.
//   y = N*s/(s + N) u,  in state form  dF/dt = N*(u - F),  y = N*(u - F)
// Ports: in u (scalar), out y (scalar, feeds through from u). States: F (the input
// low-passed at N). Parameters: N [rad/s] (filter bandwidth).
// F starts at u(t0), so y(t0) = 0: no kick from a nonzero initial input.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class Derivative : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Derivative(const Params& p);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void initialize(const Context& c) const override;

 private:
  double n_;
  InputPort u_;
  OutputPort y_;
  State f_;
};

}  // namespace blocksim::blocks
