#include "models/pneumatic/pneumatic_line.h"

#include <cmath>

#include "framework/registry.h"

namespace blocksim::pneumatic {

void PneumaticLine::declare_params(ParamSchema& s) {
  s.scalar("l", "m", "0.5", "tube length", checks::positive())
      .scalar("D", "m", "4e-3", "tube inner diameter", checks::positive())
      .scalar("mu", "Pa s", "1.81e-5", "dynamic viscosity of air (20 C)", checks::positive())
      .scalar("k", "-", "1.4", "ratio of specific heats", checks::greater_than(1))
      .scalar("R", "J/(kg K)", "287", "specific gas constant", checks::positive())
      .scalar("T", "K", "293.15", "air temperature", checks::positive());
  declare_delay_history_params(s, "kg/s");
}

PneumaticLine::PneumaticLine(const Params& p) : y0_(p.scalar("y0")) {
  const double l = p.scalar("l"), d = p.scalar("D"), rt = p.scalar("R") * p.scalar("T");
  const double c = std::sqrt(p.scalar("k") * rt);
  tau_ = l / c;
  decay_ = 32 * p.scalar("mu") / (d * d) * rt * l / (2 * c);
  mdot_in_ = declare_input("mdot_in", 1, "kg/s");
  p_ = declare_input("P", 1, "Pa");
  mdot_ = declare_output("mdot", 1, Depends::on({p_}), "kg/s");
  past_ = declare_history(mdot_in_, tau_, tau_, p.integer("buffer_limit"));
  declare_partials();
}

double PneumaticLine::attenuation(double pressure) const {
  return pressure > 0 ? std::exp(-decay_ / pressure) : 0.0;
}

void PneumaticLine::outputs(const Context& c) const {
  c.out(mdot_) = attenuation(c.in(p_)) * delayed(past_, c.time() - tau_, y0_);
}

void PneumaticLine::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  append_delay_breaking_points(t0, tau_, t_end, times);
}

void PneumaticLine::partials(const Context& c, const Partials& p) const {
  const double pressure = c.in(p_);
  if (!(pressure > 0)) return;  // phi is 0 there
  const double flow = delayed(past_, c.time() - tau_, y0_);
  p.dy_du(mdot_, p_) = attenuation(pressure) * decay_ / (pressure * pressure) * flow;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::PneumaticLine, "PneumaticLine", "pneumatic",
                        "tube: mdot = phi(P) mdot_in(t - l/c), phi = exp(-32 mu R T l/(2 D^2 P c)), c = sqrt(k R T) "
                        "(Richer & Hurmuzlu 2000); y0 before the start")
