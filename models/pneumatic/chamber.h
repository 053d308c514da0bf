// Chamber: the pressure of one cylinder chamber, adiabatic perfect gas (MODEL.md 1.3).
//   side A (cap end):  V = area*x + V0,        dP/dt = k*R*T/V * mdot - k*P/V * area*v
//   side B (rod end):  V = area*(L - x) + V0,  dP/dt = k*R*T/V * mdot + k*P/V * area*v
//   V is floored at 1e-3*V0 (see chamber_volume).
// Ports: in mdot [kg/s] net mass flow into the chamber, x [m] piston position (0 = fully
//   retracted), v [m/s] piston velocity; out P [Pa abs] (state only, no feedthrough),
//   V [m^3] chamber volume (feedthrough from x).
// State: P [Pa abs], initial P0, nominal 1e5 Pa.
// Parameters: side "A" | "B", area [m^2] piston area on that side (AA = pi*d^2/4 for A,
//   AB = AA - pi*drod^2/4 for B; required, so a B chamber never takes A's area silently),
//   L [m] stroke, V0 [m^3] dead volume, k [-], R [J/(kg K)], T [K], P0 [Pa abs].
// Partials (MODEL.md 1.3), f = dP/dt, A = +area for side A, -area for side B:
//   dV/dx = A (0 where the floor holds V), df/dP = -k*A*v/V, df/dmdot = k*R*T/V,
//   df/dv = -k*P*A/V, df/dx = -f/V * dV/dx; output P: dP/dP = 1, output V: dV/dx.
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

enum class ChamberSide { A, B };

struct ChamberConstants {
  ChamberSide side;
  double area;  // [m^2]
  double L;     // [m]
  double V0;    // [m^3]
  double k, R, T;
};

// Volume [m^3] at piston position x, never below 1e-3*V0. The end stops keep x within
// about a millimetre of [0, L], where V >= V0 - area*1e-3 (0.96*V0 with the canonical
// values), so the floor never acts on a physical trajectory; it only keeps a solver's trial
// state far past a stop from dividing by zero or flipping the sign of dP/dt, so that the
// step is rejected and retried instead of producing inf/NaN.
double chamber_volume(double x, const ChamberConstants& c);

// dP/dt [Pa/s] at pressure P, net inflow mdot, piston position x and velocity v.
double chamber_pressure_rate(double P, double mdot, double x, double v,
                             const ChamberConstants& c);
// The same at the volume V = chamber_volume(x, c), already computed.
double chamber_pressure_rate_at_volume(double P, double mdot, double V, double v,
                                       const ChamberConstants& c);

class Chamber : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Chamber(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void derivatives(const Context& c) const override;

 private:
  ChamberConstants c_;
  State P_;
  InputPort mdot_, x_, v_;
  OutputPort P_out_, V_out_;
};

}  // namespace blocksim::pneumatic
