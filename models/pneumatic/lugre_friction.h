// LuGreFriction: the LuGre dynamic friction force of the piston seals (MODEL.md 1.5).
//   g(v)  = Fc + (Fs - Fc)*exp(-(v/vs)^2)                 Stribeck curve [N]
//   dz/dt = v - sigma0*|v|*z/g(v)                          bristle deflection [m/s]
//   Ff    = sigma0*z + sigma1*dz/dt + B*v                  friction force [N]
//   At constant v, z settles at g(v)*sgn(v)/sigma0 and Ff at g(v)*sgn(v) + B*v (eq. 17),
//   at the rate sigma0*|v|/g(v) (about 1e4/s: stiff).
// Ports: in v [m/s] sliding velocity; out Ff [N] (feedthrough from v), opposing v.
// State: z [m] bristle deflection, initial 0, nominal 1e-5 m.
// Parameters: sigma0 [N/m] bristle stiffness, sigma1 [N s/m] bristle damping, B [N s/m]
//   viscous coefficient, Fc [N] Coulomb force, Fs [N] static force (>= Fc), vs [m/s]
//   Stribeck velocity.
// Partials (MODEL.md 1.5), zr = dz/dt: g' = -2*(Fs - Fc)*v/vs^2*exp(-(v/vs)^2),
//   dzr/dz = -sigma0*|v|/g,  dzr/dv = 1 - sigma0*z*(sgn(v)*g - |v|*g')/g^2
//   (at v = 0, where |v| has no derivative, sgn(0) = 0, the mean of the one-sided ones),
//   dFf/dz = sigma0 + sigma1*dzr/dz,  dFf/dv = sigma1*dzr/dv + B.
#pragma once

#include <limits>

#include "framework/block.h"

namespace blocksim::pneumatic {

struct LuGreConstants {
  double sigma0, sigma1, B, Fc, Fs, vs;
};

double lugre_stribeck(double v, const LuGreConstants& c);                // g(v) [N]
double lugre_z_rate(double v, double z, const LuGreConstants& c);        // dz/dt [m/s]
double lugre_force(double v, double z, const LuGreConstants& c);         // Ff [N]
// Ff [N] from dz/dt already computed at (v, z).
double lugre_force_at_rate(double v, double z, double z_rate, const LuGreConstants& c);

class LuGreFriction : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit LuGreFriction(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void derivatives(const Context& c) const override;

 private:
  // dz/dt at (v, z), remembered: outputs and derivatives both need it at the same
  // point (Ff reads it), and it costs an exp and a division. Mutable for the same
  // reason as Fcn's variables: each compiled model instance owns its blocks, so no
  // two threads share it. NaN at first, which equals nothing.
  double z_rate(double v, double z) const;
  mutable double memo_v_ = std::numeric_limits<double>::quiet_NaN();
  mutable double memo_z_ = std::numeric_limits<double>::quiet_NaN();
  mutable double memo_rate_ = 0.0;
  LuGreConstants c_;
  State z_;
  InputPort v_;
  OutputPort Ff_;
};

}  // namespace blocksim::pneumatic
