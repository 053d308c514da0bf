#include "blocks/control/pid.h"

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Pid::declare_params(ParamSchema& s) {
  PidSettings::declare_params(s)
      .text("structure", "error",
            "error: one input e; setpoint: inputs r and y, with e = r - y and the weights b, c",
            checks::one_of({"error", "setpoint"}))
      .scalar("b", "-", "1", "setpoint weight of the proportional term, ep = b r - y (structure = setpoint)")
      .scalar("c", "-", "1", "setpoint weight of the derivative term, ed = c r - y; 0: derivative on measurement")
      .flag("feedforward", false, "adds an input uff to u_pre (before the limits)")
      .flag("tracking", false, "adds an input track; dI/dt gets Kt (track - u), for bumpless transfer")
      .scalar("Kt", "1/s", "1", "tracking gain (tracking = true)", checks::nonnegative());
}

Pid::Pid(const Params& p)
    : pid_(p), kt_(p.scalar("Kt")), feedforward_(p.flag("feedforward")), tracking_(p.flag("tracking")) {
  feeds_through_ = pid_.kp != 0 || pid_.kd != 0;
  if (p.text("structure") == "setpoint") {
    error_inputs_.push_back({declare_input("r", 1), p.scalar("b"), 1.0, p.scalar("c")});
    error_inputs_.push_back({declare_input("y", 1), -1.0, -1.0, -1.0});
  } else {
    error_inputs_.push_back({declare_input("e", 1), 1.0, 1.0, 1.0});
  }
  if (feedforward_) uff_ = declare_input("uff", 1);
  if (tracking_) track_ = declare_input("track", 1);
  Depends d = Depends::none();
  if (feeds_through_)
    for (const auto& in : error_inputs_) d.inputs.push_back(in.port.index);
  if (feedforward_) d.inputs.push_back(uff_.index);
  u_ = declare_output("u", 1, d);
  u_unsat_ = declare_output("u_unsat", 1, d);
  i_ = declare_state("I", 0.0, 1.0);
  // F follows Kd*e; errors of order 0.1 (a 0.1 m step in the servo experiments) make it
  // about 0.1*Kd. Its absolute tolerance matters because D = N*(Kd*e - F) magnifies an
  // error in F by N; the floor keeps the nominal positive when Kd = 0.
  f_ = declare_state("F", 0.0, std::max(std::abs(pid_.kd) * 0.1, 1e-3));
  declare_partials();
}

Pid::Terms Pid::terms(const Context& c, bool all_inputs) const {
  Terms t;
  if (all_inputs || feeds_through_)
    for (const auto& in : error_inputs_) {
      const double v = c.in(in.port);
      t.ep += in.dep * v;
      t.ei += in.dei * v;
      t.ed += in.ded * v;
    }
  if (feedforward_) t.uff = c.in(uff_);
  return t;
}

double Pid::unsaturated(const Context& c, const Terms& t) const {
  return pid_.kp * t.ep + c.x(i_) + pid_.n * (pid_.kd * t.ed - c.x(f_)) + t.uff;
}

// Clamping: integrate only while that does not drive the output further into the limit.
bool Pid::clamped(double u_pre, double di) const {
  return (u_pre > pid_.umax && di > 0) || (u_pre < pid_.umin && di < 0);
}

void Pid::outputs(const Context& c) const {
  const double u_pre = unsaturated(c, terms(c, false));
  c.out(u_unsat_) = u_pre;
  c.out(u_) = std::clamp(u_pre, pid_.umin, pid_.umax);
}

void Pid::derivatives(const Context& c) const {
  // Derivatives run after every output is computed, so every input is valid here.
  const Terms t = terms(c, true);
  // Recomputed rather than read from the outputs so derivatives stand on their own.
  const double u_pre = unsaturated(c, t);
  const double u_sat = std::clamp(u_pre, pid_.umin, pid_.umax);
  double di = pid_.ki * t.ei;
  switch (pid_.anti_windup) {
    case AntiWindup::BackCalculation:
      di += pid_.kb * (u_sat - u_pre);
      break;
    case AntiWindup::Clamping:
      if (clamped(u_pre, di)) di = 0;
      break;
    case AntiWindup::None:
      break;
  }
  if (tracking_) di += kt_ * (c.in(track_) - u_sat);
  c.dx(i_) = di;
  c.dx(f_) = pid_.n * (pid_.kd * t.ed - c.x(f_));
}

void Pid::initialize(const Context& c) const {
  c.set_x(i_, 0.0);
  c.set_x(f_, pid_.kd * terms(c, false).ed);
}

void Pid::partials(const Context& c, const Partials& p) const {
  const Terms t = terms(c, true);
  const double u_pre = unsaturated(c, t);
  const double s = u_pre >= pid_.umin && u_pre <= pid_.umax ? 1.0 : 0.0;
  // di/d(u_pre) through the anti-windup and tracking terms.
  double w = tracking_ ? -kt_ * s : 0.0;
  if (pid_.anti_windup == AntiWindup::BackCalculation) w += pid_.kb * (s - 1.0);
  const bool held = pid_.anti_windup == AntiWindup::Clamping && clamped(u_pre, pid_.ki * t.ei);
  auto through_u_pre = [&](double g, auto&& dy, auto&& df) {
    dy(u_unsat_) = g;
    dy(u_) = s * g;
    df() += w * g;
  };
  for (const auto& in : error_inputs_) {
    const double g = pid_.kp * in.dep + pid_.n * pid_.kd * in.ded;
    if (feeds_through_)
      through_u_pre(g, [&](OutputPort y) -> double& { return p.dy_du(y, in.port); },
                    [&]() -> double& { return p.df_du(i_, in.port); });
    else
      p.df_du(i_, in.port) += w * g;
    p.df_du(i_, in.port) += held ? 0.0 : pid_.ki * in.dei;
    p.df_du(f_, in.port) = pid_.n * pid_.kd * in.ded;
  }
  if (feedforward_)
    through_u_pre(1.0, [&](OutputPort y) -> double& { return p.dy_du(y, uff_); },
                  [&]() -> double& { return p.df_du(i_, uff_); });
  through_u_pre(1.0, [&](OutputPort y) -> double& { return p.dy_dx(y, i_); },
                [&]() -> double& { return p.df_dx(i_, i_); });
  through_u_pre(-pid_.n, [&](OutputPort y) -> double& { return p.dy_dx(y, f_); },
                [&]() -> double& { return p.df_dx(i_, f_); });
  p.df_dx(f_, f_) = -pid_.n;
  if (tracking_) p.df_du(i_, track_) = kt_;
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Pid, "PID", "control",
                        "parallel PID, filtered derivative, setpoint weights b, c, feed-forward, tracking; "
                        "u = clamp(u_pre, umin, umax); anti-windup: back-calculation dI/dt += Kb (u - u_pre), "
                        "clamping (I held while saturated and Ki e pushes outward) or none")
