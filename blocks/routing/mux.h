// Mux: concatenates its inputs into one vector signal.
//   y = [in1; in2; ...; inN]
// Ports: in in1..inN (any widths), out y (width = sum of the input widths).
// Parameters: inputs [-] (N >= 1).
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class Mux : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Mux(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  std::vector<InputPort> in_;
  OutputPort y_;
};

}  // namespace blocksim::blocks
