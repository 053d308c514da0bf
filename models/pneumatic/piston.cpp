#include "models/pneumatic/piston.h"

#include <algorithm>
#include <numbers>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::pneumatic {

PistonGeometry piston_geometry(double d, double drod) {
  const double AA = std::numbers::pi * d * d / 4.0;
  const double Ar = std::numbers::pi * drod * drod / 4.0;
  return {AA, Ar, AA - Ar};
}

double end_stop_force(double x, double v, double L, double kstop, double cstop) {
  return end_stop_force(x < 0 ? -1 : x > L ? 1 : 0, x, v, L, kstop, cstop);
}

double end_stop_force(int contact, double x, double v, double L, double kstop, double cstop) {
  if (contact < 0) return std::max(0.0, kstop * (0.0 - x) - cstop * v);
  if (contact > 0) return -std::max(0.0, kstop * (x - L) + cstop * v);
  return 0.0;
}

double piston_net_force(double PA, double PB, double Ff, double FL, double Fstop, double Pa,
                        const PistonGeometry& g) {
  return PA * g.AA - PB * g.AB - Pa * g.Ar - Ff - FL + Fstop;
}

void Piston::declare_params(ParamSchema& s) {
  s.scalar("ML", "kg", "2.5", "load mass", checks::nonnegative());
  s.scalar("Mp", "kg", "0.15", "piston and rod mass", checks::nonnegative());
  s.scalar("d", "m", "0.015", "bore (piston diameter)", checks::positive());
  s.scalar("drod", "m", "0.006", "rod diameter, < d", checks::nonnegative());
  s.scalar("L", "m", "0.5", "stroke; x runs from 0 (retracted) to L", checks::positive());
  s.scalar("Pa", "Pa", "1e5", "ambient pressure on the rod's outer end, absolute",
           checks::positive());
  s.scalar("kstop", "N/m", "1e6", "end-stop stiffness", checks::positive());
  s.scalar("cstop", "N s/m", "3e3", "end-stop damping", checks::nonnegative());
  s.scalar("x0", "m", "0.25", "initial position, in [0, L]");
  s.scalar("v0", "m/s", "0", "initial velocity");
}

Piston::Piston(const Params& p)
    : g_(piston_geometry(p.scalar("d"), p.scalar("drod"))),
      mass_(p.scalar("ML") + p.scalar("Mp")),
      L_(p.scalar("L")),
      Pa_(p.scalar("Pa")),
      kstop_(p.scalar("kstop")),
      cstop_(p.scalar("cstop")) {
  if (!(p.scalar("drod") < p.scalar("d"))) {
    std::ostringstream s;
    s << "parameter 'drod' (" << p.scalar("drod") << " m) must be smaller than the bore d ("
      << p.scalar("d") << " m)";
    throw ParamError("drod", s.str());
  }
  if (!(mass_ > 0)) throw ParamError("ML", "the moving mass ML + Mp must be > 0");
  const double x0 = p.scalar("x0");
  if (x0 < 0 || x0 > L_) {
    std::ostringstream s;
    s << "parameter 'x0' (" << x0 << " m) must lie within the stroke [0, L] = [0, " << L_ << "]";
    throw ParamError("x0", s.str());
  }
  x_ = declare_state("x", x0, 0.1, "m");
  v_ = declare_state("v", p.scalar("v0"), 0.1, "m/s");
  PA_ = declare_input("PA", 1, "Pa");
  PB_ = declare_input("PB", 1, "Pa");
  Ff_ = declare_input("Ff", 1, "N");
  FL_ = declare_input("FL", 1, "N");
  x_out_ = declare_output("x", 1, Depends::none(), "m");
  v_out_ = declare_output("v", 1, Depends::none(), "m/s");
  Fstop_out_ = declare_output("Fstop", 1, Depends::none(), "N");
  retracted_ = declare_zero_crossing("retracted_stop");
  extended_ = declare_zero_crossing("extended_stop");
  contact_ = declare_mode("contact", x0 < 0 ? -1 : x0 > L_ ? 1 : 0);
  declare_partials();
}

void Piston::outputs(const Context& c) const {
  const double x = c.x(x_), v = c.x(v_);
  c.out(x_out_) = x;
  c.out(v_out_) = v;
  c.out(Fstop_out_) = end_stop_force(c.mode(contact_), x, v, L_, kstop_, cstop_);
}

void Piston::zero_crossings(const Context& c) const {
  c.zc(retracted_) = c.x(x_);
  c.zc(extended_) = c.x(x_) - L_;
}

void Piston::update_modes(const Context& c) const {
  const double x = c.x(x_);
  int contact = x < 0 ? -1 : x > L_ ? 1 : 0;
  // At a located impact or release x sits on the stop: the direction decides.
  if (const int r = c.crossed(retracted_); r != 0) contact = r < 0 ? -1 : 0;
  if (const int e = c.crossed(extended_); e != 0) contact = e > 0 ? 1 : 0;
  c.set_mode(contact_, contact);
}

// The stop force is this block's output Fstop, computed at the same point just
// before (Block::derivatives): not computed again.
void Piston::derivatives(const Context& c) const {
  const double v = c.x(v_);
  const double Fstop = c.out(Fstop_out_);
  c.dx(x_) = v;
  c.dx(v_) = piston_net_force(c.in(PA_), c.in(PB_), c.in(Ff_), c.in(FL_), Fstop, Pa_, g_) / mass_;
}

void Piston::partials(const Context& c, const Partials& p) const {
  const double x = c.x(x_), v = c.x(v_);
  const int contact = c.mode(contact_);
  // The stop pushes exactly when its max(0, ...) is positive; the force is then
  // -kstop*x - cstop*v plus a constant, on either stop.
  const bool pushing = (contact < 0 && kstop_ * (0.0 - x) - cstop_ * v > 0) ||
                       (contact > 0 && kstop_ * (x - L_) + cstop_ * v > 0);
  const double dF_dx = pushing ? -kstop_ : 0.0, dF_dv = pushing ? -cstop_ : 0.0;
  p.dy_dx(x_out_, x_) = 1.0;
  p.dy_dx(v_out_, v_) = 1.0;
  p.dy_dx(Fstop_out_, x_) = dF_dx;
  p.dy_dx(Fstop_out_, v_) = dF_dv;
  p.df_dx(x_, v_) = 1.0;
  p.df_dx(v_, x_) = dF_dx / mass_;
  p.df_dx(v_, v_) = dF_dv / mass_;
  p.df_du(v_, PA_) = g_.AA / mass_;
  p.df_du(v_, PB_) = -g_.AB / mass_;
  p.df_du(v_, Ff_) = -1.0 / mass_;
  p.df_du(v_, FL_) = -1.0 / mass_;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::Piston, "Piston", "pneumatic",
                        "Single-rod piston and load: force balance with end stops")
