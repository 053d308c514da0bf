// The two blocks that turn a signal into an analysis point (analysis_points.h). They
// carry the perturbation and the measurement as states, so that the model's own
// Jacobian d(dx/dt)/dx of the instrumented diagram holds all four matrices of the
// linearisation (linearizer.h): no engine change, and the analytic Jacobian's chain
// rule covers B, C and D as it covers A.
//
// AnalysisInput: y = u + d, dd/dt = 0. Inserted between a signal and its consumers;
//   the state d is the input perturbation (0 at the operating point), so the column
//   of d in the Jacobian is df/du (B) and dy/du (D).
//   Opening a loop (Simulink's loop break): y = d, the consumers read d alone, which
//   starts at the signal's value at the operating point; u no longer feeds through.
//   Ports: in u (1), out y (1). States: d (1). Partials: dy/du = 1 (not when
//   opening), dy/dd = 1; dd/dt has none.
// AnalysisOutput: dw/dt = u. Reads a signal; the row of w in the Jacobian is du/dx
//   (C) and du/dd (D). Its value is never used. Ports: in u (1). States: w (1).
//   Partials: d(dw/dt)/du = 1.
#pragma once

#include "framework/block.h"

namespace blocksim::analysis {

class AnalysisInput : public Block {
 public:
  // `opens`: the loop break form, y = d.
  AnalysisInput(bool opens, double initial);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  InputPort u_;
  OutputPort y_;
  State d_;
  bool opens_;
};

class AnalysisOutput : public Block {
 public:
  explicit AnalysisOutput(double nominal = 1);
  void outputs(const Context& c) const override;
  void derivatives(const Context& c) const override;
  void partials(const Context& c, const Partials& p) const override;

 private:
  InputPort u_;
  State w_;
};

}  // namespace blocksim::analysis
