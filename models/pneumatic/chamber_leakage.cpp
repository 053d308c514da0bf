#include "models/pneumatic/chamber_leakage.h"

#include <numbers>

#include "framework/registry.h"

namespace blocksim::pneumatic {

void ChamberLeakage::declare_params(ParamSchema& s) {
  s.scalar("d", "m", "0.015", "bore", checks::positive())
      .scalar("h", "m", "3e-6", "radial gap past the seal (0: no leak)", checks::nonnegative())
      .scalar("l", "m", "3e-3", "seal length along the bore", checks::positive())
      .scalar("mu", "Pa s", "1.81e-5", "dynamic viscosity of air (20 C)", checks::positive())
      .scalar("R", "J/(kg K)", "287", "specific gas constant", checks::positive())
      .scalar("T", "K", "293.15", "air temperature", checks::positive());
}

ChamberLeakage::ChamberLeakage(const Params& p) {
  const double h = p.scalar("h");
  k_ = std::numbers::pi * p.scalar("d") * h * h * h /
       (24 * p.scalar("mu") * p.scalar("l") * p.scalar("R") * p.scalar("T"));
  pa_ = declare_input("PA", 1, "Pa");
  pb_ = declare_input("PB", 1, "Pa");
  mdot_ = declare_output("mdot", 1, Depends::on({pa_, pb_}), "kg/s");
  declare_partials();
}

void ChamberLeakage::outputs(const Context& c) const {
  const double pa = c.in(pa_), pb = c.in(pb_);
  c.out(mdot_) = k_ * (pa * pa - pb * pb);
}

void ChamberLeakage::partials(const Context& c, const Partials& p) const {
  p.dy_du(mdot_, pa_) = 2 * k_ * c.in(pa_);
  p.dy_du(mdot_, pb_) = -2 * k_ * c.in(pb_);
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::ChamberLeakage, "ChamberLeakage", "pneumatic",
                        "leak past the piston seal, laminar compressible gap flow K (PA^2 - PB^2)")
