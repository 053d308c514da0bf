// Who sees the steps a solver back-end accepts, with the back-end's interpolant over
// each: the simulation's signal histories (framework/simulation/history_recorder.h)
// sample it inside the step instead of keeping a fixed-step buffer.
#pragma once

namespace blocksim {

// The state anywhere in the step just accepted, from the back-end's own dense
// output: CVODE's (CVodeGetDky, the Nordsieck polynomial of the step's order) or
// RK4's continuous extension (rk4_solver.cpp).
class DenseOutput {
 public:
  virtual ~DenseOutput() = default;
  // The state at t in [t_start, t_end] of the step into x (the problem's size).
  virtual void state_at(double t, double* x) const = 0;
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // The back-end accepted the step [t_start, t_end] (ending at a root where it
  // stopped at one). Called before the back-end steps again.
  virtual void step_accepted(double t_start, double t_end, const DenseOutput& dense) = 0;
};

// A back-end that reports its accepted steps (CVODE, RK4; IDA steps inside
// IDASolve's normal mode and does not) inherits this beside Solver.
class StepReporter {
 public:
  virtual ~StepReporter() = default;
  void observe_steps(StepObserver* observer) { step_observer_ = observer; }

 protected:
  StepObserver* step_observer_ = nullptr;  // sees every step when set
};

class Solver;
// `observer` sees every step `solver` accepts from now on; false when the back-end
// does not report its steps.
bool observe_steps(Solver& solver, StepObserver* observer);

}  // namespace blocksim
