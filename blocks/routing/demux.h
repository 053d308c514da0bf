// Demux: splits a vector signal into its scalar elements.
//   y_k = u[k],  k = 1..N
// Ports: in u (width N), out y1..yN (scalars). Parameters: outputs [-] (N >= 1).
#pragma once

#include <vector>

#include "framework/block.h"

namespace blocksim::blocks {

class Demux : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Demux(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  InputPort u_;
  std::vector<OutputPort> y_;
};

}  // namespace blocksim::blocks
