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
}

PneumaticLine::PneumaticLine(const Params& p) {
  const double l = p.scalar("l"), d = p.scalar("D"), rt = p.scalar("R") * p.scalar("T");
  const double c = std::sqrt(p.scalar("k") * rt);
  tau_ = l / c;
  decay_ = 32 * p.scalar("mu") / (d * d) * rt * l / (2 * c);
  mdot_in_ = declare_input("mdot_in", 1, "kg/s");
  p_ = declare_input("P", 1, "Pa");
  mdot_ = declare_output("mdot", 1, Depends::none(), "kg/s");
  w_ = declare_state("w", 0.0, 1e-3, "kg/s");
  declare_partials();
}

double PneumaticLine::attenuation(double pressure) const { return std::exp(-decay_ / pressure); }

void PneumaticLine::outputs(const Context& c) const { c.out(mdot_) = c.x(w_); }

void PneumaticLine::derivatives(const Context& c) const {
  c.dx(w_) = (attenuation(c.in(p_)) * c.in(mdot_in_) - c.x(w_)) / tau_;
}

void PneumaticLine::partials(const Context& c, const Partials& p) const {
  const double pressure = c.in(p_), phi = attenuation(pressure);
  p.dy_dx(mdot_, w_) = 1.0;
  p.df_dx(w_, w_) = -1.0 / tau_;
  p.df_du(w_, mdot_in_) = phi / tau_;
  p.df_du(w_, p_) = c.in(mdot_in_) * phi * decay_ / (pressure * pressure) / tau_;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::PneumaticLine, "PneumaticLine", "pneumatic",
                        "tube: mass flow delayed by l/c and attenuated by laminar friction (Richer & Hurmuzlu 2000)")
