// Linearisation of a diagram at an operating point.
//
// The diagram is instrumented with its analysis points (analysis_points.h): each
// input is a state d with dd/dt = 0 whose value is added to a signal, each output a
// state w with dw/dt = y. The Jacobian J = d(dx/dt)/dx of the instrumented model,
// ordered (plant states x, inputs d, outputs w), is then
//       x   d   w
//   x [ A   B   0 ]
//   d [ 0   0   0 ]
//   w [ C   D   0 ]
// so one Jacobian gives all four matrices. J is the analytic Jacobian (the chain
// rule over the blocks' partials, framework/jacobian/analytic_jacobian.h) when every
// block that matters provides partials and the diagram has no algebraic loop; else
// central differences of compute_derivatives, step h_j = 1e-6 max(|x_j|, nominal_j)
// (the loops solved at every point), and LinearModel::method says so and why.
//
// Modes of hybrid blocks are taken as they are at the operating point: they are
// chosen from the signals there, then frozen (zero-crossing detection on) while J
// is evaluated, so a difference step never switches a formula. Discrete blocks hold
// their outputs between hits: they contribute no sensitivity (a sampled controller
// is seen as a constant; linearise its continuous twin).
#pragma once

#include <string>
#include <vector>

#include "framework/analysis/analysis_points.h"
#include "framework/analysis/linear_model.h"
#include "framework/analysis/operating_point.h"
#include "framework/model/compiled_model.h"

namespace blocksim::analysis {

struct LinearizeOptions {
  AnalysisPoints points;
  // "auto" (analytic when available), "analytic" (an error otherwise) or "fd".
  std::string jacobian = "auto";
};

// Linearises `diagram` (consumed) at `op`. InputError for unknown signals or states of
// `op`, for no analysis point, or for jacobian="analytic" when it is unavailable;
// SolverError when the model is not finite at the point or its loops do not settle.
LinearModel linearize(Diagram diagram, const OperatingPoint& op, const LinearizeOptions& options);

// d(dx/dt)/dx of a compiled model at (t, x), dense, with modes frozen as above.
// `method` receives "analytic" or "central differences", `reason` why differences.
Eigen::MatrixXd model_jacobian(CompiledModel& model, double t, const std::vector<double>& x,
                               const std::string& jacobian, std::string& method, std::string& reason);

// Why a linearisation of this model at any analysis point would need differences:
// its algebraic loops, or the first continuous block with outputs or states that
// provides no partials; "" when it is analytic everywhere (`blocksim check`).
std::string analytic_linearization_unavailable(const CompiledModel& model);

// Units of the model's states, by state name (from the blocks' declarations).
std::vector<std::string> state_units(const CompiledModel& model);

}  // namespace blocksim::analysis
