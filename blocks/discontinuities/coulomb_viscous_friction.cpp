#include "blocks/discontinuities/coulomb_viscous_friction.h"

#include "framework/registry.h"

namespace blocksim::blocks {

void CoulombViscousFriction::declare_params(ParamSchema& s) {
  s.scalar("Fc", "N", "1", "Coulomb friction level (the jump at u = 0 is 2 Fc)", checks::nonnegative())
      .scalar("Fv", "N s/m", "0", "viscous friction gain");
}

CoulombViscousFriction::CoulombViscousFriction(const Params& p) : fc_(p.scalar("Fc")), fv_(p.scalar("Fv")) {
  u_ = declare_input("u", Width::inherited());
  y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
  zero_ = declare_zero_crossing("zero", Width::of(u_));
  sign_ = declare_mode("sign", 0, Width::of(u_));
  declare_partials();
}

void CoulombViscousFriction::outputs(const Context& c) const {
  auto u = c.in_vec(u_);
  auto y = c.out_vec(y_);
  for (size_t i = 0; i < u.size(); ++i) y[i] = c.mode(sign_, static_cast<int>(i)) * fc_ + fv_ * u[i];
}

void CoulombViscousFriction::partials(const Context& c, const Partials& p) const {
  for (int i = 0, n = static_cast<int>(c.in_vec(u_).size()); i < n; ++i) p.dy_du(y_, u_, i, i) = fv_;
}

void CoulombViscousFriction::zero_crossings(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) c.zc(zero_, static_cast<int>(i)) = u[i];
}

void CoulombViscousFriction::update_modes(const Context& c) const {
  auto u = c.in_vec(u_);
  for (size_t i = 0; i < u.size(); ++i) {
    const int e = static_cast<int>(i);
    const int crossed = c.crossed(zero_, e);
    // At a located crossing u is 0 up to rounding: the direction says which sign follows.
    const int s = crossed != 0 ? crossed : u[i] > 0 ? 1 : u[i] < 0 ? -1 : c.mode(sign_, e);
    c.set_mode(sign_, s, e);
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::CoulombViscousFriction, "CoulombViscousFriction", "discontinuities",
                        "y = sign(u) Fc + Fv u, elementwise, the sign change a located event")
