// CoulombViscousFriction: Coulomb plus viscous friction, elementwise (Simulink's
// Coulomb and Viscous Friction; Armstrong-Helouvry, Dupont & Canudas de Wit,
// Automatica 30(7), 1994, eq. 2 without the Stribeck term):
//   y = sign(u) * Fc + Fv * u,   with y = 0 at u = 0
// The sign is a mode per element (-1, 0, +1), held while integrating so each step
// sees a linear function; the surface "zero" = u locates the sign change.
// Ports: in u (any width; a velocity), out y (width of u; a force).
// Modes: sign (width of u). Parameters: Fc [N] >= 0 (Coulomb level), Fv [N s/m] (viscous gain).
// Partials: dy/du = Fv.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class CoulombViscousFriction : public Block {
 public:
  static void declare_params(ParamSchema& s);
  explicit CoulombViscousFriction(const Params& p);
  void outputs(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  double fc_, fv_;
  InputPort u_;
  OutputPort y_;
  ZeroCrossing zero_;
  Mode sign_;
};

}  // namespace blocksim::blocks
