// ProportionalValve: the spool of a proportional 5/3 valve with second-order dynamics,
// voltage to spool position. A spool is a mass on a centring spring driven by a
// solenoid force proportional to the (saturated) voltage (Richer & Hurmuzlu, "A High
// Performance Pneumatic Force Actuator System: Part I - Nonlinear Mathematical Model",
// ASME J. Dyn. Syst. Meas. Control 122(3), 2000: the valve's spool dynamics), written
// with its natural frequency wn and damping ratio zeta:
//   uc = clamp(u, -umax, umax)
//   dX/dt = Xd,   dXd/dt = wn^2 (Cv*uc - X) - 2 zeta wn Xd          (static gain Cv, MODEL.md 1.2)
//   s = X / (Cv*umax)       (the normalised spool position, in [-1, 1] at steady state)
// The flow paths follow from s through the valve's measured flow characteristic, a
// Lookup1D (area fraction against s), and ValvePaths (valve_paths.h).
// Ports: in u [V]; out X [m] spool displacement, s [-] normalised spool position
// (states only: no direct feedthrough).
// States: X [m], Xd [m/s], at rest at X = 0.
// Parameters: Cv [m/V], umax [V], wn [rad/s] > 0, zeta [-] > 0.
// Partials: dX/dX = 1, ds/dX = 1/(Cv umax); d(dX/dt)/dXd = 1,
//   d(dXd/dt)/dX = -wn^2, /dXd = -2 zeta wn, /du = wn^2 Cv (0 beyond +-umax).
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

class ProportionalValve : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit ProportionalValve(const Params& p);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  double cv_, umax_, wn_, zeta_;
  InputPort u_;
  OutputPort x_out_, s_out_;
  State x_, xd_;
};

}  // namespace blocksim::pneumatic
