// HitCrossing: an event each time the input crosses a level in the chosen direction
// (Simulink's Hit Crossing), for users' own events.
//   surface "level" = u - offset; each located crossing is an event of the log
//   count = number of such crossings since the start
// The solver stops exactly at each crossing (with zero-crossing detection on; off,
// nothing is detected and count stays 0).
// Ports: in u (scalar), out count (scalar, steps by 1 at each crossing).
// Modes: count. Parameters: offset [-], direction [-] (rising, falling or either).
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class HitCrossing : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit HitCrossing(const Params& p);
  void outputs(const Context& c) const override;
  void zero_crossings(const Context& c) const override;
  void on_crossing(const Context& c) const override;

 private:
  double offset_;
  InputPort u_;
  OutputPort count_;
  ZeroCrossing level_;
  Mode n_;
};

}  // namespace blocksim::blocks
