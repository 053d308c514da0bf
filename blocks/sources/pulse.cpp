#include "blocks/sources/pulse.h"

#include "blocks/sources/periodic.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Pulse::declare_params(ParamSchema& s) {
  s.scalar("amplitude", "-", "1", "output during the pulse")
      .scalar("period", "s", "1", "pulse period", checks::positive())
      .scalar("duty", "-", "0.5", "pulse width as a fraction of the period, in (0, 1)",
              [](const ParamValue& v) { return v.scalar > 0 && v.scalar < 1 ? "" : "must be in (0, 1)"; })
      .scalar("delay", "s", "0", "time of the first rising edge", checks::nonnegative());
}

Pulse::Pulse(const Params& p)
    : amplitude_(p.scalar("amplitude")),
      period_(p.scalar("period")),
      duty_(p.scalar("duty")),
      delay_(p.scalar("delay")) {
  y_ = declare_output("y", 1, Depends::none());
}

void Pulse::outputs(const Context& c) const {
  const double t = c.time();
  // The falling edge up to rounding belongs to the low part, as the rising one to the high.
  const bool high = t >= delay_ && cycle_fraction(t, delay_, period_) < duty_ - 1e-9;
  c.out(y_) = high ? amplitude_ : 0.0;
}

void Pulse::discontinuities(double t0, double t_end, std::vector<double>& times) const {
  const double edges[] = {0.0, duty_};
  cycle_edges(delay_, period_, edges, t0, t_end, times);
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Pulse, "Pulse", "sources",
                        "rectangular pulses: amplitude for duty*period of every period from delay on, else 0")
