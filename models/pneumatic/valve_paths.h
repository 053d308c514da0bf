// ValvePaths: a 5/3 valve's four flow paths from its signed metering area (the output
// of the valve's flow characteristic, a Lookup1D of the spool position).
//   A > 0:  area_PA = area_BE = A        (supply -> A, B -> exhaust)   (MODEL.md 1.2)
//   A < 0:  area_PB = area_AE = -A       (supply -> B, A -> exhaust)
//   A = 0:  all closed
// The open pair is a mode (the sign of A) with the surface "A=0" = A, as in Valve4Way;
// every area is continuous in A.
// Ports: in A [m^2]; out area_PA, area_AE, area_PB, area_BE [m^2].
// Modes: direction (-1, 0, +1).
// Partials: each open path's area has slope +1 (A > 0) or -1 (A < 0) in A.
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

class ValvePaths : public Block {
 public:
  explicit ValvePaths(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  InputPort a_;
  OutputPort pa_, ae_, pb_, be_;
  ZeroCrossing sign_change_;
  Mode direction_;
};

}  // namespace blocksim::pneumatic
