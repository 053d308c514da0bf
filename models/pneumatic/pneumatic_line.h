// PneumaticLine: the tube between a valve port and a chamber, as a delayed and
// attenuated mass flow (Richer & Hurmuzlu, "A High Performance Pneumatic Force
// Actuator System: Part I", ASME J. Dyn. Syst. Meas. Control 122(3), 2000, the tube
// model: the flow at the chamber end is the valve-end flow delayed by the acoustic
// travel time and attenuated by the tube's laminar friction):
//   mdot_out(t) = phi * mdot_in(t - tau),   tau = l / c,  c = sqrt(k R T)
//   phi = exp(-Rt R T l / (2 P c)),          Rt = 32 mu / D^2   (laminar resistance)
// Until blocksim has a transport delay, the delay is approximated by a first-order lag
// of the same time constant (1/(tau s + 1) has the same mean delay tau as e^(-tau s)):
//   dw/dt = (phi(P) * mdot_in - w) / tau,   mdot_out = w
// Ports: in mdot_in [kg/s] (valve end), P [Pa abs] (the line's pressure, the
// chamber's); out mdot [kg/s] (chamber end; a state: no direct feedthrough).
// States: w [kg/s], starting at 0.
// Parameters: l [m] length, D [m] inner diameter, mu [Pa s], k [-], R [J/(kg K)], T [K].
// Partials: dmdot/dw = 1; d(dw/dt)/dw = -1/tau, /dmdot_in = phi/tau,
//   /dP = mdot_in phi Rt R T l / (2 c P^2) / tau.
#pragma once

#include "framework/block.h"

namespace blocksim::pneumatic {

class PneumaticLine : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit PneumaticLine(const Params& p);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

  double delay() const { return tau_; }
  double attenuation(double pressure) const;  // phi(P)

 private:
  double tau_;
  double decay_;  // Rt R T l / (2 c): phi = exp(-decay_/P)
  InputPort mdot_in_, p_;
  OutputPort mdot_;
  State w_;
};

}  // namespace blocksim::pneumatic
