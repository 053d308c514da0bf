#include "blocks/control/pid.h"

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Pid::declare_params(ParamSchema& s) { PidSettings::declare_params(s); }

Pid::Pid(const Params& p) : pid_(p) {
  feeds_through_ = pid_.kp != 0 || pid_.kd != 0;
  e_ = declare_input("e", 1);
  Depends d = feeds_through_ ? Depends::on({e_}) : Depends::none();
  u_ = declare_output("u", 1, d);
  u_unsat_ = declare_output("u_unsat", 1, d);
  i_ = declare_state("I", 0.0, 1.0);
  // F follows Kd*e; errors of order 0.1 (a 0.1 m step in the servo experiments) make it
  // about 0.1*Kd. Its absolute tolerance matters because D = N*(Kd*e - F) magnifies an
  // error in F by N; the floor keeps the nominal positive when Kd = 0.
  f_ = declare_state("F", 0.0, std::max(std::abs(pid_.kd) * 0.1, 1e-3));
  declare_partials();
}

void Pid::outputs(const Context& c) const {
  const double e = error(c);
  const double u_pre = pid_.kp * e + c.x(i_) + pid_.n * (pid_.kd * e - c.x(f_));
  c.out(u_unsat_) = u_pre;
  c.out(u_) = std::clamp(u_pre, pid_.umin, pid_.umax);
}

void Pid::derivatives(const Context& c) const {
  // Derivatives run after every output is computed, so e is always valid here.
  const double e = c.in(e_);
  const double d = pid_.n * (pid_.kd * e - c.x(f_));
  // Recomputed rather than read from the outputs so derivatives stand on their own.
  const double u_pre = pid_.kp * e + c.x(i_) + d;
  const double u_sat = std::clamp(u_pre, pid_.umin, pid_.umax);
  double di = pid_.ki * e;
  switch (pid_.anti_windup) {
    case AntiWindup::BackCalculation:
      di += pid_.kb * (u_sat - u_pre);
      break;
    case AntiWindup::Clamping:
      // Integrate only while that does not drive the output further into the limit.
      if ((u_pre > pid_.umax && di > 0) || (u_pre < pid_.umin && di < 0)) di = 0;
      break;
    case AntiWindup::None:
      break;
  }
  c.dx(i_) = di;
  c.dx(f_) = d;
}

void Pid::initialize(const Context& c) const {
  c.set_x(i_, 0.0);
  c.set_x(f_, pid_.kd * error(c));
}

void Pid::partials(const Context& c, const Partials& p) const {
  const double e = c.in(e_);
  const double u_pre = pid_.kp * e + c.x(i_) + pid_.n * (pid_.kd * e - c.x(f_));
  const double s = u_pre >= pid_.umin && u_pre <= pid_.umax ? 1.0 : 0.0;
  const double g_e = pid_.kp + pid_.n * pid_.kd, g_i = 1.0, g_f = -pid_.n;
  if (feeds_through_) {
    p.dy_du(u_unsat_, e_) = g_e;
    p.dy_du(u_, e_) = s * g_e;
  }
  p.dy_dx(u_unsat_, i_) = g_i;
  p.dy_dx(u_unsat_, f_) = g_f;
  p.dy_dx(u_, i_) = s * g_i;
  p.dy_dx(u_, f_) = s * g_f;
  p.df_du(f_, e_) = pid_.n * pid_.kd;
  p.df_dx(f_, f_) = -pid_.n;
  switch (pid_.anti_windup) {
    case AntiWindup::BackCalculation:
      p.df_du(i_, e_) = pid_.ki + pid_.kb * (s - 1.0) * g_e;
      p.df_dx(i_, i_) = pid_.kb * (s - 1.0) * g_i;
      p.df_dx(i_, f_) = pid_.kb * (s - 1.0) * g_f;
      break;
    case AntiWindup::Clamping: {
      const double di = pid_.ki * e;
      const bool held = (u_pre > pid_.umax && di > 0) || (u_pre < pid_.umin && di < 0);
      p.df_du(i_, e_) = held ? 0.0 : pid_.ki;
      break;
    }
    case AntiWindup::None:
      p.df_du(i_, e_) = pid_.ki;
      break;
  }
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Pid, "PID", "control",
                        "parallel PID with filtered derivative, output limits and anti-windup")
