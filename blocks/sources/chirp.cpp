#include "blocks/sources/chirp.h"

#include <cmath>
#include <numbers>

#include "framework/error.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Chirp::declare_params(ParamSchema& s) {
  s.scalar("amplitude", "-", "1", "peak value")
      .scalar("f0", "Hz", "0.1", "frequency at t = 0")
      .scalar("f1", "Hz", "10", "frequency at t = T")
      .scalar("T", "s", "10", "time at which the frequency is f1", checks::positive())
      .text("sweep", "linear", "how the frequency goes from f0 to f1: linear or logarithmic",
            checks::one_of({"linear", "logarithmic"}));
}

Chirp::Chirp(const Params& p)
    : amplitude_(p.scalar("amplitude")),
      f0_(p.scalar("f0")),
      f1_(p.scalar("f1")),
      t_(p.scalar("T")),
      logarithmic_(p.text("sweep") == "logarithmic") {
  if (logarithmic_ && !(f0_ > 0))
    throw ParamError("f0", "parameter 'f0' must be > 0 for a logarithmic sweep");
  if (logarithmic_ && !(f1_ > 0))
    throw ParamError("f1", "parameter 'f1' must be > 0 for a logarithmic sweep");
  if (logarithmic_ && f0_ == f1_)
    throw ParamError("f1", "parameter 'f1' must differ from f0 for a logarithmic sweep (a constant frequency is Sine)");
  y_ = declare_output("y", 1, Depends::none());
}

double Chirp::frequency(double t) const {
  return logarithmic_ ? f0_ * std::pow(f1_ / f0_, t / t_) : f0_ + (f1_ - f0_) * t / t_;
}

double Chirp::phase(double t) const {
  const double two_pi = 2 * std::numbers::pi;
  if (!logarithmic_) return two_pi * (f0_ * t + (f1_ - f0_) * t * t / (2 * t_));
  const double r = f1_ / f0_;
  return two_pi * f0_ * t_ * (std::pow(r, t / t_) - 1) / std::log(r);
}

void Chirp::outputs(const Context& c) const { c.out(y_) = amplitude_ * std::sin(phase(c.time())); }

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Chirp, "Chirp", "sources",
                        "sine sweeping from f0 at t = 0 to f1 at t = T, linearly or logarithmically")
