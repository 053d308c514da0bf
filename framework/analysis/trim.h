// Operating points by trim: states (and free inputs) such that the chosen state
// derivatives vanish, as Simulink's findop or OpenModelica's steady-state solve.
//
//   unknowns  z = (the states not fixed, the free inputs' values)
//   residual  r(z) = the chosen derivatives dx_i/dt, each scaled by 1/nominal_i
//   solve     min |r(z)|^2 by Levenberg-Marquardt (Nocedal & Wright, Numerical
//             Optimization, 10.3): step (J^T J + mu diag(J^T J)) dz = -J^T r, mu
//             halved on success and multiplied by 4 on failure, from the start point.
// J is the columns of the linearisation (linearizer.h: A for states, B for the
// free inputs, analytic where the blocks give partials). Least squares, so the
// problem need not be square: more unknowns than equations (a valve's closed
// chambers leave the pressures free) gives the solution nearest the start; more
// equations than unknowns the best fit, whose residual says so.
// A free input is an analysis input (analysis_points.h) at a signal: d is added to
// it, and the trimmed d is reported (set the source that drives it accordingly).
#pragma once

#include <string>
#include <vector>

#include "framework/analysis/operating_point.h"
#include "framework/model/diagram.h"

namespace blocksim::analysis {

struct TrimSpec {
  OperatingPoint start;                  // time and states to start from
  std::vector<StateValue> fixed;         // states held at these values
  std::vector<std::string> free_inputs;  // signals where an input d is free
  std::vector<std::string> zero;         // derivatives that must vanish; empty: all states'
  std::string jacobian = "auto";         // as LinearizeOptions::jacobian
  double tolerance = 1e-10;              // on max |r_i| (scaled derivatives)
  int max_iterations = 200;
};

struct TrimResult {
  OperatingPoint point;  // every state of the diagram
  std::vector<std::pair<std::string, double>> inputs;  // the free inputs' d
  double residual = 0;   // max |dx_i/dt| / nominal_i over the chosen derivatives
  int iterations = 0;
  bool converged = false;
  std::string method;    // the Jacobian's: "analytic" or "central differences"
  std::vector<std::pair<std::string, double>> derivatives;  // every chosen dx_i/dt at the point
};

// InputError for unknown states or signals, a state both fixed and named free, or
// nothing left to solve for; SolverError when the model is not finite at an iterate.
// Not converging is no error: the result says so, with the best point found.
TrimResult trim(Diagram diagram, const TrimSpec& spec);

}  // namespace blocksim::analysis
