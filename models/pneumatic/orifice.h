// Orifice: the signed mass flow of air through one restriction of a given area.
//   r = Pd/Pu with Pu = max(p1, p2), Pd = min(p1, p2)                  (MODEL.md 1.1)
//   choked    (r <= Pcr):          m = Cf*area*C1*Pu/sqrt(T)
//   subsonic  (Pcr < r <= r_lam):  m = Cf*area*C2*Pu/sqrt(T) * r^(1/k) * sqrt(1 - r^((k-1)/k))
//   laminar   (r > r_lam):         m = m_sub(r_lam) * (1 - r)/(1 - r_lam)
//   mdot = +m if p1 > p2, -m if p1 < p2, so mdot(p1, p2) = -mdot(p2, p1); 0 if area <= 0.
// C1, C2 and Pcr come from gas_constants(k, R) (gas.h).
// Ports: in p1 [Pa abs], p2 [Pa abs], area [m^2]; out mdot [kg/s], positive from p1 to p2.
// Parameters: Cf [-] discharge coefficient, T [K] upstream temperature, k [-], R [J/(kg K)],
//   r_lam [-] start of the laminar band, in (Pcr, 1).
#pragma once

#include "framework/block.h"
#include "models/pneumatic/gas.h"

namespace blocksim::pneumatic {

struct OrificeConstants {
  double Cf;
  double sqrt_T;
  GasConstants gas;
  double r_lam;
  double psi_lam;  // subsonic_flow_function(r_lam, k), cached for the laminar band
};

// Validates and precomputes; throws ParamError naming k, T, Cf or r_lam when unusable.
OrificeConstants orifice_constants(double Cf, double T, double k, double R, double r_lam);

// r^(1/k) * sqrt(1 - r^((k-1)/k)), the subsonic flow function, for 0 <= r <= 1.
double subsonic_flow_function(double r, double k);

// Signed mass flow from p1 to p2 [kg/s] through `area` [m^2]. A non-positive area or
// upstream pressure gives 0 (solver trial iterates may produce either).
double orifice_mass_flow(double p1, double p2, double area, const OrificeConstants& c);

class Orifice : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Orifice(const Params& p);
  void outputs(const Context& c) const override;

 private:
  OrificeConstants c_;
  InputPort p1_, p2_, area_;
  OutputPort mdot_;
};

}  // namespace blocksim::pneumatic
