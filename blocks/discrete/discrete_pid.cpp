#include "blocks/discrete/discrete_pid.h"

#include <algorithm>
#include <sstream>

#include "blocks/discrete/sample_time_params.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void DiscretePid::declare_params(ParamSchema& s) {
  s.scalar("Kp", "-", std::nullopt, "proportional gain, units of u per unit of e")
      .scalar("Ki", "1/s", std::nullopt, "integral gain, units of u per (unit of e * s)")
      .scalar("Kd", "s", std::nullopt, "derivative gain, units of u per (unit of e / s)")
      .scalar("N", "rad/s", "100", "derivative filter bandwidth", checks::positive())
      .scalar("Kb", "1/s", "1", "back-calculation gain (anti_windup = back-calculation)", checks::nonnegative())
      .scalar("umin", "-", "-inf", "lower output limit (-inf: none)")
      .allow_infinite()
      .scalar("umax", "-", "inf", "upper output limit (inf: none)")
      .allow_infinite()
      .text("anti_windup", "back-calculation", "back-calculation, clamping or none",
            checks::one_of({"back-calculation", "clamping", "none"}))
      .text("derivative", "backward-euler", "filter discretisation: backward-euler or tustin",
            checks::one_of({"backward-euler", "tustin"}));
  declare_sample_time_params(s);
}

DiscretePid::DiscretePid(const Params& p)
    : kp_(p.scalar("Kp")),
      ki_(p.scalar("Ki")),
      kd_(p.scalar("Kd")),
      n_(p.scalar("N")),
      kb_(p.scalar("Kb")),
      umin_(p.scalar("umin")),
      umax_(p.scalar("umax")),
      ts_(p.scalar("Ts")) {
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
  tustin_ = p.text("derivative") == "tustin";
  declare_sample_time(sample_time_from(p));
  feeds_through_ = kp_ != 0 || kd_ != 0;
  e_ = declare_input("e", 1);
  Depends d = feeds_through_ ? Depends::on({e_}) : Depends::none();
  u_ = declare_output("u", 1, d);
  u_unsat_ = declare_output("u_unsat", 1, d);
  i_ = declare_discrete_state("I", 0.0);
  f_ = declare_discrete_state("F", 0.0);
  e_prev_ = declare_discrete_state("e_prev", 0.0);
}

DiscretePid::Step DiscretePid::step(const Context& c) const {
  Step s{};
  s.e = error(c);
  const double a = ts_ * n_;
  s.f = tustin_ ? ((1 - a / 2) * c.xd(f_) + a / 2 * kd_ * (s.e + c.xd(e_prev_))) / (1 + a / 2)
                : (c.xd(f_) + a * kd_ * s.e) / (1 + a);
  s.u_pre = kp_ * s.e + c.xd(i_) + n_ * (kd_ * s.e - s.f);
  s.u = std::clamp(s.u_pre, umin_, umax_);
  return s;
}

void DiscretePid::outputs(const Context& c) const {
  const Step s = step(c);
  c.out(u_unsat_) = s.u_pre;
  c.out(u_) = s.u;
}

void DiscretePid::update(const Context& c) const {
  // Runs after every output of this hit, so e is valid even without feedthrough.
  Step s = step(c);
  const double e = c.in(e_);
  double di = ki_ * e;
  switch (anti_windup_) {
    case AntiWindup::BackCalculation:
      di += kb_ * (s.u - s.u_pre);
      break;
    case AntiWindup::Clamping:
      if ((s.u_pre > umax_ && di > 0) || (s.u_pre < umin_ && di < 0)) di = 0;
      break;
    case AntiWindup::None:
      break;
  }
  c.xd_next(i_)[0] = c.xd(i_) + ts_ * di;
  c.xd_next(f_)[0] = s.f;
  c.xd_next(e_prev_)[0] = s.e;
}

void DiscretePid::initialize(const Context& c) const {
  c.set_xd(i_, 0.0);
  c.set_xd(f_, kd_ * error(c));
  c.set_xd(e_prev_, error(c));
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::DiscretePid, "DiscretePID", "discrete",
                        "the PID controller at sample hits: forward-Euler integral, backward-Euler or Tustin derivative")
