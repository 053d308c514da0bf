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
// Partials (MODEL.md 1.1): with m = K*area*Pu*phi(r), K = Cf/sqrt(T), r = Pd/Pu,
//   dm/darea = K*Pu*phi,  dm/dPu = K*area*(phi - r*phi'),  dm/dPd = K*area*phi'
//   phi = C1, phi' = 0                                                   (choked)
//   phi = C2*psi(r), psi' = r^(1/k-1)*sqrt(1-a)/k - (k-1)/(2k*sqrt(1-a)),
//     a = r^((k-1)/k)                                                    (subsonic)
//   phi = C2*psi(r_lam)*(1-r)/(1-r_lam), phi' = -C2*psi(r_lam)/(1-r_lam)   (laminar)
// and for p1 < p2 (mdot = -m with Pu = p2): dmdot/dp1 = -dm/dPd, dmdot/dp2 = -dm/dPu.
// At p1 = p2 the laminar slope (mdot is 0 there, its derivative is not); a closed
// path (area <= 0) or Pu <= 0 has zero partials, as its flow is identically 0.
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

// d mdot / d(p1, p2, area) of orifice_mass_flow, as documented above.
struct OrificeFlowPartials {
  double dp1 = 0, dp2 = 0, darea = 0;
};
OrificeFlowPartials orifice_mass_flow_partials(double p1, double p2, double area, const OrificeConstants& c);

class Orifice : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit Orifice(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  OrificeConstants c_;
  InputPort p1_, p2_, area_;
  OutputPort mdot_;
};

}  // namespace blocksim::pneumatic
