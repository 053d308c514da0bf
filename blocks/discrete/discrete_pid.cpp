#include "blocks/discrete/discrete_pid.h"

#include <algorithm>

#include "blocks/discrete/sample_time_params.h"
#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void DiscretePid::declare_params(ParamSchema& s) {
  PidSettings::declare_params(s).text("derivative", "backward-euler", "filter discretisation: backward-euler or tustin",
                                      checks::one_of({"backward-euler", "tustin"}));
  declare_sample_time_params(s);
}

DiscretePid::DiscretePid(const Params& p) : pid_(p), ts_(p.scalar("Ts")) {
  tustin_ = p.text("derivative") == "tustin";
  declare_sample_time(sample_time_from(p));
  feeds_through_ = pid_.kp != 0 || pid_.kd != 0;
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
  const double a = ts_ * pid_.n;
  s.f = tustin_ ? ((1 - a / 2) * c.xd(f_) + a / 2 * pid_.kd * (s.e + c.xd(e_prev_))) / (1 + a / 2)
                : (c.xd(f_) + a * pid_.kd * s.e) / (1 + a);
  s.u_pre = pid_.kp * s.e + c.xd(i_) + pid_.n * (pid_.kd * s.e - s.f);
  s.u = std::clamp(s.u_pre, pid_.umin, pid_.umax);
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
  double di = pid_.ki * e;
  switch (pid_.anti_windup) {
    case AntiWindup::BackCalculation:
      di += pid_.kb * (s.u - s.u_pre);
      break;
    case AntiWindup::Clamping:
      if ((s.u_pre > pid_.umax && di > 0) || (s.u_pre < pid_.umin && di < 0)) di = 0;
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
  c.set_xd(f_, pid_.kd * error(c));
  c.set_xd(e_prev_, error(c));
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::DiscretePid, "DiscretePID", "discrete",
                        "the PID controller at sample hits: forward-Euler integral, backward-Euler or Tustin derivative")
