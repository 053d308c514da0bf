// Integrators behind one interface: CVODE BDF (stiff, default), CVODE Adams
// (non-stiff) and fixed-step classical RK4. The simulation loop drives them with
// output times and stop times (discontinuities) and restarts them after each stop.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/solvers/solver_choices.h"

namespace blocksim {

struct SparsityPattern;

// The ODE the solver integrates. rhs returns 0 on success, > 0 for a recoverable
// failure (a non-finite value: the solver may retry with a smaller step), < 0 fatal.
class OdeProblem {
 public:
  virtual ~OdeProblem() = default;
  virtual int size() const = 0;
  virtual int rhs(double t, const double* x, double* dx) = 0;
  virtual const std::vector<double>& nominals() const = 0;  // per-state magnitude
  virtual const std::vector<std::string>& state_names() const = 0;
  // Structural nonzeros of d(rhs)/dx, for the band and sparse linear solvers; null
  // when unknown (then every entry counts as a nonzero).
  virtual const SparsityPattern* jacobian_pattern() { return nullptr; }
  // The analytic d(rhs)/dx: why the problem has none ("" when it has one), and its
  // values at (t, x) on jacobian_pattern()'s nonzeros in CSC order (returns 0, > 0
  // for a recoverable failure such as a non-finite value, < 0 fatal).
  virtual std::string analytic_jacobian_unavailable() { return "the problem provides none"; }
  virtual int analytic_jacobian(double /*t*/, const double* /*x*/, double* /*values*/) { return -1; }
  // Zero-crossing functions whose roots the solver locates (events): how many, their
  // values at (t, x) (returns 0, nonzero on failure), and per function which sign
  // changes count (+1 rising only, -1 falling only, 0 both).
  virtual int num_roots() const { return 0; }
  virtual int roots(double /*t*/, const double* /*x*/, double* /*g*/) { return 0; }
  virtual const std::vector<int>& root_directions() const;
};

struct SolverOptions {
  // auto: cvode-bdf, or ida for a diagram with algebraic loops (resolve_solver_method).
  SolverMethod method = SolverMethod::Auto;
  double rtol = 1e-6;
  double atol = 0;         // absolute tolerance per unit of nominal; 0: same as rtol
  double max_step = 0;     // 0: unlimited
  double fixed_step = 1e-4;  // rk4
  long max_steps = 500000;   // per output interval
  // cvode-bdf's Newton linear solver: dense | band | klu | auto (see
  // kAutoSparseStates). Ignored by cvode-adams and rk4.
  LinearSolverKind linear_solver = LinearSolverKind::Auto;
  // cvode-bdf's Jacobian: analytic (the chain rule over the blocks' partials,
  // framework/jacobian/analytic_jacobian.h; an error when a block that matters has none) | fd
  // (difference quotients: CVODE's own for dense and band, coloured for klu) | auto
  // (analytic when every block that matters provides partials, else fd). IDA always
  // uses its own difference quotients; cvode-adams and rk4 need no Jacobian.
  JacobianKind jacobian = JacobianKind::Auto;
};

// `auto` takes KLU from this many states on, unless the Jacobian pattern is more
// than kAutoSparseFill full; dense otherwise. Measured on copies of the cascade
// actuator (bench_scaling): KLU with the coloured Jacobian is as fast as dense at 7
// states, 1.7x faster at 28 and 2.8x at 56, because the dense solver needs one
// right-hand side per state per Jacobian and an n^3 factorisation. The shipped
// diagrams (6 and 7 states) stay on the dense solver, so their results are as
// before; a nearly full pattern gains nothing from colouring or sparse LU.
inline constexpr int kAutoSparseStates = 20;
inline constexpr double kAutoSparseFill = 0.25;

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;
  long jac_evals = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long restarts = 0;  // re-initialisations at discontinuities, events and sample hits
  long root_evals = 0;  // evaluations of the zero-crossing functions
  // Wall time in the Jacobians the engine computes (analytic, coloured FD for klu);
  // CVODE's internal dense and band difference quotients are not timed (0).
  double jac_seconds = 0;
  SolverStats& operator+=(const SolverStats& o);
};

class Solver {
 public:
  virtual ~Solver() = default;
  // (Re)starts at t with state x: at the start and after every discontinuity.
  virtual void reset(double t, const double* x) = 0;
  // Integrates to t_out without stepping past t_stop (t_out <= t_stop) and writes the
  // state at t_out into x. Throws SolverError on failure. A backend that locates
  // roots (locates_roots()) stops earlier at the first root of the problem's
  // zero-crossing functions in (t, t_out]: then at_root() is true and x holds the
  // state at root_time(), the first time at or just past the root (where each
  // crossed function has its new sign, or is zero).
  virtual void advance(double t_out, double t_stop, double* x) = 0;
  // CVODE: its root-finding (CVodeRootInit, CVodeGetRootInfo). RK4: a sign change over
  // a step is located by bisection on the RK4 step length from the step's start.
  // A backend without it returns false and the loop detects no crossing.
  virtual bool locates_roots() const { return false; }
  virtual bool at_root() const { return false; }
  virtual double root_time() const { return 0; }
  // Per function at that root: +1 crossed rising, -1 falling, 0 not crossed.
  virtual const std::vector<int>& roots_found() const;
  virtual SolverStats stats() const = 0;
  virtual std::string name() const = 0;
  // The Newton iteration's linear solver as chosen ("dense", "band", "klu"), or ""
  // for a method without one.
  virtual std::string linear_solver() const { return ""; }
  // The Newton iteration's Jacobian as chosen ("analytic", "fd"), or "" for a method
  // without one.
  virtual std::string jacobian() const { return ""; }
};

// A back-end that locates the roots of the problem's zero-crossing functions (CVODE,
// IDA, RK4): it records where its last advance stopped, and these report it.
class RootLocatingSolver : public Solver {
 public:
  bool locates_roots() const final { return true; }
  bool at_root() const final { return at_root_; }
  double root_time() const final { return root_time_; }
  const std::vector<int>& roots_found() const final { return roots_found_; }

 protected:
  // Where the last advance stopped: at a root at time t, or not (t unused then).
  void stopped(bool at_root, double t) {
    at_root_ = at_root;
    root_time_ = t;
  }
  // Sizes roots_found_ for `count` functions and returns their directions: the
  // problem's, 0 (either way) for those it leaves out.
  std::vector<int> start_roots(int count, std::vector<int> declared) {
    roots_found_.assign(static_cast<size_t>(count), 0);
    declared.resize(static_cast<size_t>(count), 0);
    return declared;
  }
  std::vector<int> roots_found_;  // per function: +1 rising, -1 falling, 0 not crossed

 private:
  bool at_root_ = false;
  double root_time_ = 0;
};

// The back-end for options.method (`auto`: cvode-bdf, the problem being an ODE).
std::unique_ptr<Solver> make_solver(const SolverOptions& options, OdeProblem& problem);

}  // namespace blocksim
