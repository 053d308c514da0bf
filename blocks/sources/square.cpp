#include "blocks/sources/square.h"

#include <cmath>
#include <numbers>

#include "blocks/sources/periodic.h"
#include "framework/registry.h"

namespace blocksim::blocks {
namespace {

void declare_wave_params(ParamSchema& s) {
  s.scalar("amplitude", "-", "1", "peak value")
      .scalar("frequency", "Hz", "1", "cycles per second", checks::positive())
      .scalar("phase", "rad", "0", "phase at t = 0");
}

// The first cycle start at or before t = 0: phase/(2 pi) of a cycle has passed at t = 0.
double cycle_start(const Params& p) {
  const double cycles = p.scalar("phase") / (2 * std::numbers::pi);
  return -(cycles - std::floor(cycles)) / p.scalar("frequency");
}

}  // namespace

void Square::declare_params(ParamSchema& s) { declare_wave_params(s); }

Square::Square(const Params& p)
    : amplitude_(p.scalar("amplitude")), period_(1 / p.scalar("frequency")), start_(cycle_start(p)) {
  y_ = declare_output("y", 1, Depends::none());
}

void Square::outputs(const Context& c) const {
  c.out(y_) = cycle_fraction(c.time(), start_, period_) < 0.5 - 1e-9 ? amplitude_ : -amplitude_;
}

void Square::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  const double edges[] = {0.0, 0.5};
  cycle_edges(start_, period_, edges, t0, t_end, times);
}

void Sawtooth::declare_params(ParamSchema& s) { declare_wave_params(s); }

Sawtooth::Sawtooth(const Params& p)
    : amplitude_(p.scalar("amplitude")), period_(1 / p.scalar("frequency")), start_(cycle_start(p)) {
  y_ = declare_output("y", 1, Depends::none());
}

void Sawtooth::outputs(const Context& c) const {
  c.out(y_) = amplitude_ * (2 * cycle_fraction(c.time(), start_, period_) - 1);
}

void Sawtooth::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  const double edges[] = {0.0};
  cycle_edges(start_, period_, edges, t0, t_end, times);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Square, "Square", "sources",
                        "square wave: +amplitude for the first half of every cycle, -amplitude for the second")
BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Sawtooth, "Sawtooth", "sources",
                        "sawtooth wave rising from -amplitude to +amplitude over each cycle")
