// ExampleBacklash (registered under that type, so it never clashes with the built-in
// ideal Backlash): play of width w between a driving member u and a driven one y (gears,
// a lead screw), the "dead-zone model" of M. Nordin and P.-O. Gutman, "Controlling
// mechanical systems with backlash - a survey", Automatica 38 (2002), section 2.1,
// with a massless, viscously damped driven side:
//   T dy/dt = DZ(u - y),   DZ(d) = d - w/2 (d > w/2),  0 (|d| <= w/2),  d + w/2 (d < -w/2)
// While the play is open y stays put; in contact y follows u at distance w/2 with the
// time constant T (contact stiffness over damping). As T -> 0 this is the ideal
// backlash (hysteresis) model: y = u -+ w/2 while pushed, held while u reverses.
// Ports: in u, out y (scalars, the unit of u). States: y, starting at y0.
// Modes: contact (+1 pushed up, 0 in the play, -1 pushed down), chosen from the
// surfaces upper = u - y - w/2 and lower = u - y + w/2 (the kinks of DZ, located
// exactly so the solver never steps across one).
// Parameters: width w [-] >= 0, T [s] > 0, y0 [-].
// Partials: dy/dy = 1; d(dy/dt)/du = c/T, d(dy/dt)/dy = -c/T, c = 1 in contact, 0 in the play.
#pragma once

#include "framework/block.h"

namespace backlash {

class Backlash : public blocksim::Block {
 public:
  static void declare_params(blocksim::ParamSchema& s);
  explicit Backlash(const blocksim::Params& p);
  void outputs(const blocksim::Context& c) const override;
  void derivatives(const blocksim::Context& c) const override;
  void initialize(const blocksim::Context& c) const override;
  void zero_crossings(const blocksim::Context& c) const override;
  void update_modes(const blocksim::Context& c) const override;
  void partials(const blocksim::Context& c, const blocksim::Partials& p) const override;

 private:
  int contact_from(double gap) const;  // the mode DZ(gap) selects
  double half_width_, time_constant_;
  blocksim::InputPort u_;
  blocksim::OutputPort y_;
  blocksim::State position_;
  blocksim::ZeroCrossing upper_, lower_;
  blocksim::Mode contact_;
};

}  // namespace backlash
