// Piston: the motion of the single-rod piston and its load, with end stops (MODEL.md 1.4).
//   (ML + Mp)*dv/dt = PA*AA - PB*AB - Pa*Ar - Ff - FL + Fstop,   dx/dt = v
//   AA = pi*d^2/4, Ar = pi*drod^2/4, AB = AA - Ar (pressures absolute: PA = PB = Pa gives 0)
//   end stops, one-sided spring-dampers that push and never pull:
//     x < 0:  Fstop =  max(0, kstop*(0 - x) - cstop*v)
//     x > L:  Fstop = -max(0, kstop*(x - L) + cstop*v),   else Fstop = 0
// Contact is a mode (-1 on the retracted stop, 0 free, +1 on the extended stop) with the
// surfaces "retracted_stop" = x and "extended_stop" = x - L: with zero-crossing
// detection the solver locates each impact and release, and Fstop's formula (above,
// with the max(0, ...) that keeps a stop from pulling) switches exactly there.
// Ports: in PA, PB [Pa abs] chamber pressures, Ff [N] friction (opposes positive v),
//   FL [N] external load (opposes positive x); out x [m], v [m/s] (states, no
//   feedthrough), Fstop [N] end-stop force (from the states only).
// States: x [m] (initial x0, nominal 0.1 m), v [m/s] (initial v0, nominal 0.1 m/s).
// Parameters: ML [kg] load mass, Mp [kg] piston and rod mass, d [m] bore, drod [m] rod
//   diameter (< d), L [m] stroke, Pa [Pa abs] ambient pressure, kstop [N/m], cstop [N s/m],
//   x0 [m] in [0, L], v0 [m/s].
// Partials (MODEL.md 1.4), M = ML + Mp: d(dx/dt)/dv = 1; d(dv/dt)/d(PA, PB, Ff, FL) =
//   (AA, -AB, -1, -1)/M; d(dv/dt)/d(x, v) = dFstop/d(x, v)/M with, in a contact mode
//   while the stop pushes (the max(0, ...) positive), dFstop/d(x, v) = (-kstop, -cstop),
//   and 0 free or while the stop would pull. Outputs x, v: 1; Fstop: as above.
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

struct PistonGeometry {
  double AA;  // cap-side area [m^2]
  double Ar;  // rod cross-section [m^2]
  double AB;  // rod-side annulus [m^2]
};

PistonGeometry piston_geometry(double d, double drod);

// The end-stop force [N] at position x, velocity v for a stroke [0, L].
double end_stop_force(double x, double v, double L, double kstop, double cstop);
// The same in a given contact mode: -1 the retracted stop's formula, +1 the extended
// stop's, 0 none (free).
double end_stop_force(int contact, double x, double v, double L, double kstop, double cstop);

// The net force [N] on piston and load, Fstop included.
double piston_net_force(double PA, double PB, double Ff, double FL, double Fstop, double Pa,
                        const PistonGeometry& g);

class Piston : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Piston(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void derivatives(const Context& c) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  PistonGeometry g_;
  double mass_, L_, Pa_, kstop_, cstop_;
  State x_, v_;
  InputPort PA_, PB_, Ff_, FL_;
  OutputPort x_out_, v_out_, Fstop_out_;
  ZeroCrossing retracted_, extended_;
  Mode contact_;
};

}  // namespace blocksim::pneumatic
