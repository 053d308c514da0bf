#include "models/pneumatic/orifice.h"

#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::pneumatic {

OrificeConstants orifice_constants(double Cf, double T, double k, double R, double r_lam) {
  if (!(k > 1)) throw ParamError("k", "parameter 'k' must be > 1 for the orifice law");
  if (!(R > 0)) throw ParamError("R", "parameter 'R' must be > 0");
  if (!(T > 0)) throw ParamError("T", "parameter 'T' must be > 0 (absolute temperature, K)");
  if (!(Cf > 0)) throw ParamError("Cf", "parameter 'Cf' must be > 0");
  OrificeConstants c{Cf, std::sqrt(T), gas_constants(k, R), r_lam, 0.0};
  if (!(r_lam > c.gas.Pcr && r_lam < 1)) {
    std::ostringstream s;
    s << "parameter 'r_lam' must lie in (Pcr, 1) = (" << c.gas.Pcr << ", 1) for k = " << k
      << ", got " << r_lam << "; the canonical value is 0.999";
    throw ParamError("r_lam", s.str());
  }
  c.psi_lam = subsonic_flow_function(r_lam, k);
  return c;
}

double subsonic_flow_function(double r, double k) {
  return std::pow(r, 1.0 / k) * std::sqrt(1.0 - std::pow(r, (k - 1.0) / k));
}

double orifice_mass_flow(double p1, double p2, double area, const OrificeConstants& c) {
  if (!(area > 0) || p1 == p2) return 0.0;
  const bool forward = p1 > p2;
  const double pu = forward ? p1 : p2;
  const double pd = forward ? p2 : p1;
  if (!(pu > 0)) return 0.0;
  const double r = pd / pu;
  const double scale = c.Cf * area * pu / c.sqrt_T;
  double m;
  if (r <= c.gas.Pcr) {
    m = scale * c.gas.C1;
  } else if (r <= c.r_lam) {
    m = scale * c.gas.C2 * subsonic_flow_function(r, c.gas.k);
  } else {
    // Linear in Pu - Pd, so the slope stays finite at zero pressure drop (Newton needs it).
    m = scale * c.gas.C2 * c.psi_lam * (1.0 - r) / (1.0 - c.r_lam);
  }
  return forward ? m : -m;
}

OrificeFlowPartials orifice_mass_flow_partials(double p1, double p2, double area, const OrificeConstants& c) {
  OrificeFlowPartials d;
  const bool forward = p1 >= p2;  // at p1 = p2 the laminar band's slope, either way
  const double pu = forward ? p1 : p2;
  const double pd = forward ? p2 : p1;
  if (!(area > 0) || !(pu > 0)) return d;
  const double r = pd / pu;
  const double k = c.gas.k;
  const double kk = c.Cf / c.sqrt_T;
  double phi, dphi;
  if (r <= c.gas.Pcr) {
    phi = c.gas.C1;
    dphi = 0.0;
  } else if (r <= c.r_lam) {
    const double a = std::pow(r, (k - 1.0) / k);
    const double root = std::sqrt(1.0 - a);
    phi = c.gas.C2 * std::pow(r, 1.0 / k) * root;
    dphi = c.gas.C2 * (std::pow(r, 1.0 / k - 1.0) * root / k - (k - 1.0) / (2.0 * k * root));
  } else {
    phi = c.gas.C2 * c.psi_lam * (1.0 - r) / (1.0 - c.r_lam);
    dphi = -c.gas.C2 * c.psi_lam / (1.0 - c.r_lam);
  }
  const double dm_dpu = kk * area * (phi - r * dphi);
  const double dm_dpd = kk * area * dphi;
  const double dm_darea = kk * pu * phi;
  if (forward) d = {dm_dpu, dm_dpd, dm_darea};
  else d = {-dm_dpd, -dm_dpu, -dm_darea};
  return d;
}

void Orifice::declare_params(ParamSchema& s) {
  s.scalar("Cf", "-", "0.75", "discharge coefficient (sharp-edged metering: 0.6-0.8)",
           checks::all_of({checks::positive(), checks::in_range(0, 1)}));
  s.scalar("T", "K", "293.15", "upstream gas temperature", checks::positive());
  s.scalar("k", "-", "1.4", "ratio of specific heats", checks::greater_than(1));
  s.scalar("R", "J/(kg K)", "287", "specific gas constant", checks::positive());
  s.scalar("r_lam", "-", "0.999", "pressure ratio above which the flow is laminar, in (Pcr, 1)",
           checks::all_of({checks::positive(), checks::in_range(0, 1)}));
}

Orifice::Orifice(const Params& p)
    : c_(orifice_constants(p.scalar("Cf"), p.scalar("T"), p.scalar("k"), p.scalar("R"),
                           p.scalar("r_lam"))) {
  p1_ = declare_input("p1", 1, "Pa");
  p2_ = declare_input("p2", 1, "Pa");
  area_ = declare_input("area", 1, "m^2");
  mdot_ = declare_output("mdot", 1, Depends::on({p1_, p2_, area_}), "kg/s");
  declare_partials();
}

void Orifice::outputs(const Context& c) const {
  // Two of the valve's four paths are closed at any time: they read no pressure.
  const double area = c.in(area_);
  c.out(mdot_) = area > 0 ? orifice_mass_flow(c.in(p1_), c.in(p2_), area, c_) : 0.0;
}

void Orifice::partials(const Context& c, const Partials& p) const {
  const OrificeFlowPartials d = orifice_mass_flow_partials(c.in(p1_), c.in(p2_), c.in(area_), c_);
  p.dy_du(mdot_, p1_) = d.dp1;
  p.dy_du(mdot_, p2_) = d.dp2;
  p.dy_du(mdot_, area_) = d.darea;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::Orifice, "Orifice", "pneumatic",
                        "Signed mass flow through an orifice: choked, subsonic or laminar")
