#include "models/pneumatic/lugre_friction.h"

#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::pneumatic {

double lugre_stribeck(double v, const LuGreConstants& c) {
  const double s = v / c.vs;
  return c.Fc + (c.Fs - c.Fc) * std::exp(-s * s);
}

double lugre_z_rate(double v, double z, const LuGreConstants& c) {
  return v - c.sigma0 * std::abs(v) * z / lugre_stribeck(v, c);
}

double lugre_force(double v, double z, const LuGreConstants& c) {
  return lugre_force_at_rate(v, z, lugre_z_rate(v, z, c), c);
}

double lugre_force_at_rate(double v, double z, double z_rate, const LuGreConstants& c) {
  return c.sigma0 * z + c.sigma1 * z_rate + c.B * v;
}

void LuGreFriction::declare_params(ParamSchema& s) {
  s.scalar("sigma0", "N/m", "1e5", "bristle stiffness", checks::positive());
  s.scalar("sigma1", "N s/m", "500", "bristle damping", checks::nonnegative());
  s.scalar("B", "N s/m", "10", "viscous friction coefficient", checks::nonnegative());
  s.scalar("Fc", "N", "4", "Coulomb friction force", checks::positive());
  s.scalar("Fs", "N", "6", "static (breakaway) friction force, >= Fc", checks::positive());
  s.scalar("vs", "m/s", "0.01", "Stribeck velocity", checks::positive());
}

LuGreFriction::LuGreFriction(const Params& p)
    : c_{p.scalar("sigma0"), p.scalar("sigma1"), p.scalar("B"),
         p.scalar("Fc"),     p.scalar("Fs"),     p.scalar("vs")} {
  if (c_.Fs < c_.Fc) {
    std::ostringstream s;
    s << "parameter 'Fs' (" << c_.Fs << " N) must be >= the Coulomb force Fc (" << c_.Fc
      << " N)";
    throw ParamError("Fs", s.str());
  }
  z_ = declare_state("z", 0.0, 1e-5, "m");
  v_ = declare_input("v", 1, "m/s");
  Ff_ = declare_output("Ff", 1, Depends::on({v_}), "N");
  declare_partials();
}

double LuGreFriction::z_rate(double v, double z) const {
  if (v != memo_v_ || z != memo_z_) {
    memo_rate_ = lugre_z_rate(v, z, c_);
    memo_v_ = v;
    memo_z_ = z;
  }
  return memo_rate_;
}

void LuGreFriction::outputs(const Context& c) const {
  const double v = c.in(v_), z = c.x(z_);
  c.out(Ff_) = lugre_force_at_rate(v, z, z_rate(v, z), c_);
}

void LuGreFriction::derivatives(const Context& c) const {
  c.dx(z_) = z_rate(c.in(v_), c.x(z_));
}

void LuGreFriction::partials(const Context& c, const Partials& p) const {
  const double v = c.in(v_), z = c.x(z_);
  const double s = v / c_.vs;
  const double g = lugre_stribeck(v, c_);
  const double dg = -2.0 * (c_.Fs - c_.Fc) * s / c_.vs * std::exp(-s * s);
  const double sgn = (v > 0) - (v < 0);
  const double dzr_dz = -c_.sigma0 * std::abs(v) / g;
  const double dzr_dv = 1.0 - c_.sigma0 * z * (sgn * g - std::abs(v) * dg) / (g * g);
  p.df_dx(z_, z_) = dzr_dz;
  p.df_du(z_, v_) = dzr_dv;
  p.dy_dx(Ff_, z_) = c_.sigma0 + c_.sigma1 * dzr_dz;
  p.dy_du(Ff_, v_) = c_.sigma1 * dzr_dv + c_.B;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::LuGreFriction, "LuGreFriction", "pneumatic",
                        "LuGre dynamic friction force with Stribeck effect")
