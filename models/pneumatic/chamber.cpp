#include "models/pneumatic/chamber.h"

#include <algorithm>

#include "framework/registry.h"

namespace blocksim::pneumatic {

double chamber_volume(double x, const ChamberConstants& c) {
  const double stroke = c.side == ChamberSide::A ? x : c.L - x;
  return std::max(c.area * stroke + c.V0, 1e-3 * c.V0);
}

double chamber_pressure_rate(double P, double mdot, double x, double v,
                             const ChamberConstants& c) {
  return chamber_pressure_rate_at_volume(P, mdot, chamber_volume(x, c), v, c);
}

double chamber_pressure_rate_at_volume(double P, double mdot, double V, double v,
                                       const ChamberConstants& c) {
  // dV/dt: A grows as the piston extends (v > 0), B shrinks.
  const double dV = c.side == ChamberSide::A ? c.area * v : -c.area * v;
  return c.k * (c.R * c.T * mdot - P * dV) / V;
}

void Chamber::declare_params(ParamSchema& s) {
  s.text("side", "A", "which chamber: A (cap end, V grows with x) or B (rod end)",
         checks::one_of({"A", "B"}));
  s.scalar("area", "m^2", std::nullopt,
           "piston area on this side: pi*d^2/4 for A, pi*(d^2 - drod^2)/4 for B",
           checks::positive());
  s.scalar("L", "m", "0.5", "stroke", checks::positive());
  s.scalar("V0", "m^3", "5e-6", "dead volume at the end of the stroke (end cap, port, tube)",
           checks::positive());
  s.scalar("k", "-", "1.4", "ratio of specific heats (1 would be isothermal)",
           checks::in_range(1, 2));
  s.scalar("R", "J/(kg K)", "287", "specific gas constant", checks::positive());
  s.scalar("T", "K", "293.15", "temperature of the air flowing in", checks::positive());
  s.scalar("P0", "Pa", "1e5", "initial pressure, absolute", checks::positive());
}

Chamber::Chamber(const Params& p)
    : c_{p.text("side") == "B" ? ChamberSide::B : ChamberSide::A,
         p.scalar("area"),
         p.scalar("L"),
         p.scalar("V0"),
         p.scalar("k"),
         p.scalar("R"),
         p.scalar("T")} {
  P_ = declare_state("P", p.scalar("P0"), 1e5, "Pa");
  mdot_ = declare_input("mdot", 1, "kg/s");
  x_ = declare_input("x", 1, "m");
  v_ = declare_input("v", 1, "m/s");
  P_out_ = declare_output("P", 1, Depends::none(), "Pa");
  V_out_ = declare_output("V", 1, Depends::on({x_}), "m^3");
  declare_partials();
}

void Chamber::outputs(const Context& c) const {
  c.out(P_out_) = c.x(P_);
  c.out(V_out_) = chamber_volume(c.in(x_), c_);
}

// The volume is this block's output V, computed at the same point just before
// (Block::derivatives): not computed again.
void Chamber::derivatives(const Context& c) const {
  c.dx(P_) = chamber_pressure_rate_at_volume(c.x(P_), c.in(mdot_), c.out(V_out_), c.in(v_), c_);
}

void Chamber::partials(const Context& c, const Partials& p) const {
  const double P = c.x(P_), x = c.in(x_), v = c.in(v_);
  const double signed_area = c_.side == ChamberSide::A ? c_.area : -c_.area;
  const double stroke = c_.side == ChamberSide::A ? x : c_.L - x;
  const double V = chamber_volume(x, c_);
  const double dV_dx = c_.area * stroke + c_.V0 >= 1e-3 * c_.V0 ? signed_area : 0.0;
  const double f = chamber_pressure_rate(P, c.in(mdot_), x, v, c_);
  p.dy_dx(P_out_, P_) = 1.0;
  p.dy_du(V_out_, x_) = dV_dx;
  p.df_dx(P_, P_) = -c_.k * signed_area * v / V;
  p.df_du(P_, mdot_) = c_.k * c_.R * c_.T / V;
  p.df_du(P_, v_) = -c_.k * P * signed_area / V;
  p.df_du(P_, x_) = -f / V * dV_dx;
}

}  // namespace blocksim::pneumatic

BLOCKSIM_REGISTER_BLOCK(blocksim::pneumatic::Chamber, "Chamber", "pneumatic",
                        "Adiabatic pressure of one cylinder chamber (side A or B)")
