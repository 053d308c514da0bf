#include "blocks/control/pid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Pid::declare_params(ParamSchema& s) {
  s.scalar("Kp", "-", std::nullopt, "proportional gain, units of u per unit of e")
      .scalar("Ki", "1/s", std::nullopt, "integral gain, units of u per (unit of e * s)")
      .scalar("Kd", "s", std::nullopt, "derivative gain, units of u per (unit of e / s)")
      .scalar("N", "rad/s", "100", "derivative filter bandwidth", checks::positive())
      .scalar("Kb", "1/s", "1", "back-calculation gain (anti_windup = back-calculation)",
              checks::nonnegative())
      .scalar("umin", "-", "-inf", "lower output limit (-inf: none)")
      .allow_infinite()
      .scalar("umax", "-", "inf", "upper output limit (inf: none)")
      .allow_infinite()
      .text("anti_windup", "back-calculation", "back-calculation, clamping or none",
            checks::one_of({"back-calculation", "clamping", "none"}));
}

Pid::Pid(const Params& p)
    : kp_(p.scalar("Kp")),
      ki_(p.scalar("Ki")),
      kd_(p.scalar("Kd")),
      n_(p.scalar("N")),
      kb_(p.scalar("Kb")),
      umin_(p.scalar("umin")),
      umax_(p.scalar("umax")) {
  if (!(umin_ < umax_)) {
    std::ostringstream m;
    m << "parameter 'umin' (" << umin_ << ") must be below 'umax' (" << umax_
      << "); swap them, or leave both out for no limit";
    throw ParamError("umin", m.str());
  }
  const std::string& aw = p.text("anti_windup");
  anti_windup_ = aw == "back-calculation" ? AntiWindup::BackCalculation
                 : aw == "clamping"       ? AntiWindup::Clamping
                                          : AntiWindup::None;
  feeds_through_ = kp_ != 0 || kd_ != 0;
  e_ = declare_input("e", 1);
  Depends d = feeds_through_ ? Depends::on({e_}) : Depends::none();
  u_ = declare_output("u", 1, d);
  u_unsat_ = declare_output("u_unsat", 1, d);
  i_ = declare_state("I", 0.0, 1.0);
  // F follows Kd*e; errors of order 0.1 (a 0.1 m step in the servo experiments) make it
  // about 0.1*Kd. Its absolute tolerance matters because D = N*(Kd*e - F) magnifies an
  // error in F by N; the floor keeps the nominal positive when Kd = 0.
  f_ = declare_state("F", 0.0, std::max(std::abs(kd_) * 0.1, 1e-3));
  declare_partials();
}

void Pid::outputs(const Context& c) const {
  const double e = error(c);
  const double u_pre = kp_ * e + c.x(i_) + n_ * (kd_ * e - c.x(f_));
  c.out(u_unsat_) = u_pre;
  c.out(u_) = std::clamp(u_pre, umin_, umax_);
}

void Pid::derivatives(const Context& c) const {
  // Derivatives run after every output is computed, so e is always valid here.
  const double e = c.in(e_);
  const double d = n_ * (kd_ * e - c.x(f_));
  // Recomputed rather than read from the outputs so derivatives stand on their own.
  const double u_pre = kp_ * e + c.x(i_) + d;
  const double u_sat = std::clamp(u_pre, umin_, umax_);
  double di = ki_ * e;
  switch (anti_windup_) {
    case AntiWindup::BackCalculation:
      di += kb_ * (u_sat - u_pre);
      break;
    case AntiWindup::Clamping:
      // Integrate only while that does not drive the output further into the limit.
      if ((u_pre > umax_ && di > 0) || (u_pre < umin_ && di < 0)) di = 0;
      break;
    case AntiWindup::None:
      break;
  }
  c.dx(i_) = di;
  c.dx(f_) = d;
}

void Pid::initialize(const Context& c) const {
  c.set_x(i_, 0.0);
  c.set_x(f_, kd_ * error(c));
}

void Pid::partials(const Context& c, const Partials& p) const {
  const double e = c.in(e_);
  const double u_pre = kp_ * e + c.x(i_) + n_ * (kd_ * e - c.x(f_));
  const double s = u_pre >= umin_ && u_pre <= umax_ ? 1.0 : 0.0;
  const double g_e = kp_ + n_ * kd_, g_i = 1.0, g_f = -n_;
  if (feeds_through_) {
    p.dy_du(u_unsat_, e_) = g_e;
    p.dy_du(u_, e_) = s * g_e;
  }
  p.dy_dx(u_unsat_, i_) = g_i;
  p.dy_dx(u_unsat_, f_) = g_f;
  p.dy_dx(u_, i_) = s * g_i;
  p.dy_dx(u_, f_) = s * g_f;
  p.df_du(f_, e_) = n_ * kd_;
  p.df_dx(f_, f_) = -n_;
  switch (anti_windup_) {
    case AntiWindup::BackCalculation:
      p.df_du(i_, e_) = ki_ + kb_ * (s - 1.0) * g_e;
      p.df_dx(i_, i_) = kb_ * (s - 1.0) * g_i;
      p.df_dx(i_, f_) = kb_ * (s - 1.0) * g_f;
      break;
    case AntiWindup::Clamping: {
      const double di = ki_ * e;
      const bool held = (u_pre > umax_ && di > 0) || (u_pre < umin_ && di < 0);
      p.df_du(i_, e_) = held ? 0.0 : ki_;
      break;
    }
    case AntiWindup::None:
      p.df_du(i_, e_) = ki_;
      break;
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Pid, "PID", "control",
                        "parallel PID with filtered derivative, output limits and anti-windup")
