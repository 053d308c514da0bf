// Valve4Way: a zero-lapped, leak-free 4-way (5/3) proportional valve, voltage to areas.
//   uc = clamp(u, -umax, umax),  X = Cv*uc,  Av = (Cv*|uc|)^2 * pi/4         (MODEL.md 1.2)
//   uc > 0: area_PA = area_BE = Av (supply -> A, B -> exhaust), area_PB = area_AE = 0
//   uc < 0: area_PB = area_AE = Av (supply -> B, A -> exhaust), area_PA = area_BE = 0
//   uc = 0: all four areas 0. Every area is continuous in u since Av(0) = 0.
// Ports: in u [V]; out X [m] spool displacement, Av [m^2] metering area, area_PA, area_AE,
//   area_PB, area_BE [m^2] the path areas to feed the four Orifice blocks.
// Parameters: Cv [m/V] spool gain, umax [V] saturation.
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

struct ValveOpening {
  double X;   // spool displacement [m]
  double Av;  // metering area [m^2]
  double area_PA, area_AE, area_PB, area_BE;  // [m^2]
};

ValveOpening valve_4way_opening(double u, double Cv, double umax);

class Valve4Way : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Valve4Way(const Params& p);
  void outputs(const Context& c) const override;

 private:
  double Cv_, umax_;
  InputPort u_;
  OutputPort X_, Av_, PA_, AE_, PB_, BE_;
};

}  // namespace blocksim::pneumatic
