// ChamberLeakage: air leaking past the piston seal from chamber A to chamber B,
// isothermal laminar compressible flow through the narrow annular gap between piston
// and bore, unrolled into a slit of width pi*d (Arkilic, Schmidt & Breuer, "Gaseous
// Slip Flow in Long Microchannels", J. Microelectromech. Syst. 6(2), 1997, eq. 13
// without the slip term; the gap is narrow, h << d, and long, h << l):
//   mdot = pi d h^3 / (24 mu l R T) * (PA^2 - PB^2)                [kg/s], A -> B
// Ports: in PA, PB [Pa abs]; out mdot [kg/s] (positive from A to B).
// Parameters: d [m] bore, h [m] radial gap, l [m] seal length, mu [Pa s] air
//   viscosity, R [J/(kg K)], T [K].
// Partials: dmdot/dPA = 2 K PA, dmdot/dPB = -2 K PB, K = pi d h^3 / (24 mu l R T).
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

class ChamberLeakage : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit ChamberLeakage(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  double conductance() const { return k_; }  // K [kg/(s Pa^2)]

 private:
  double k_;
  InputPort pa_, pb_;
  OutputPort mdot_;
};

}  // namespace blocksim::pneumatic
