// Fcn: a scalar function of scalar inputs, written as an expression (muparser).
//   y = expr(u1, ..., uN)
// The expression names the inputs u1..uN or, the same values, in1..inN; with one
// input also `u`. Any other name is a parameter of the enclosing scopes (the
// diagram's, a subsystem instance's), resolved when the block is built, so
// "K*u^2 + x0" reads K and x0 from there; those names (u, uK, inK) are the block's
// own and never read a parameter. It may use pi, e (unless a parameter of that name
// shadows them) and muparser's functions (sin, exp, sqrt, abs, min, max,
// if-then-else `c ? a : b`, ...). Compiled once in the constructor.
// Ports: in u (N = 1) or in1..inN (scalars), out y (scalar).
// Parameters: expr [-] (text), inputs [-] (N >= 1).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/block.h"

namespace mu {
class Parser;
}

namespace blocksim::blocks {

class Fcn : public Block {
 public:
  static void declare_params(ParamSchema& s);
  // u, u1, u2, ..., in1, in2, ...: the names Fcn binds to its inputs.
  static bool is_input_name(const std::string& name);
  explicit Fcn(const Params& p);
  ~Fcn() override;
  void outputs(const Context& c) const override;

 private:
  std::unique_ptr<mu::Parser> parser_;
  // muparser reads its variables through the addresses given at compile time, so the
  // const hook has to write them: hence `mutable`. This is safe because each compiled
  // model instance owns its blocks (parallel runs build their own), so no two threads
  // share this storage. Sized once; never resized, so the addresses stay valid.
  mutable std::vector<double> vars_;
  std::vector<InputPort> in_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
