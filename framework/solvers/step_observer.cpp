#include "framework/solvers/step_observer.h"

#include "framework/solvers/solver.h"

namespace blocksim {

bool observe_steps(Solver& solver, StepObserver* observer) {
  auto* reporter = dynamic_cast<StepReporter*>(&solver);
  if (reporter == nullptr) return false;
  reporter->observe_steps(observer);
  return true;
}

}  // namespace blocksim
