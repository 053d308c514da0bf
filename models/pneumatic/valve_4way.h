// Valve4Way: a zero-lapped, leak-free 4-way (5/3) proportional valve, voltage to areas.
//   uc = clamp(u, -umax, umax),  X = Cv*uc,  Av = (Cv*|uc|)^2 * pi/4         (MODEL.md 1.2)
//   uc > 0: area_PA = area_BE = Av (supply -> A, B -> exhaust), area_PB = area_AE = 0
//   uc < 0: area_PB = area_AE = Av (supply -> B, A -> exhaust), area_PA = area_BE = 0
//   uc = 0: all four areas 0. Every area is continuous in u since Av(0) = 0.
// The flow direction is a mode (sign of u: +1, 0, -1) with the surface "u=0" = u:
// with zero-crossing detection the solver locates each sign change of u, and which
// paths are open switches exactly there.
// Ports: in u [V]; out X [m] spool displacement, Av [m^2] metering area, area_PA, area_AE,
//   area_PB, area_BE [m^2] the path areas to feed the four Orifice blocks.
// Parameters: Cv [m/V] spool gain, umax [V] saturation.
// Partials (MODEL.md 1.2), s = 1 for |u| <= umax, else 0: dX/du = Cv*s,
//   dAv/du = (pi/2)*Cv*X*s, and each path area's is dAv/du when the mode opens it, else 0.
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

struct ValveOpening {
  double X;   // spool displacement [m]
  double Av;  // metering area [m^2]
  double area_PA, area_AE, area_PB, area_BE;  // [m^2]
};

ValveOpening valve_4way_opening(double u, double Cv, double umax);
// The same with the open paths chosen by `direction` (+1: P->A, B->E; -1: P->B, A->E;
// 0: closed) instead of by the sign of u.
ValveOpening valve_4way_opening(double u, double Cv, double umax, int direction);

class Valve4Way : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Valve4Way(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  double Cv_, umax_;
  InputPort u_;
  OutputPort X_, Av_, PA_, AE_, PB_, BE_;
  ZeroCrossing sign_change_;
  Mode direction_;
};

}  // namespace blocksim::pneumatic
