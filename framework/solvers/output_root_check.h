// The zero-crossing check at output times that CVODE's one-step mode leaves out.
// CVODE compares the surfaces' signs at the ends of the steps it takes. A surface
// driven by a source (a sine through a backlash) may change sign well inside a long
// step whose state hardly moves, and back again, or change sign with the state's
// error estimate never asking for a shorter step: the step ends then show no
// crossing. Checking the signs again at every output time, where the row evaluates
// every output anyway, finds those at the cost of the surfaces' own hooks; a
// crossing found there is located by bisection on the solver's interpolant.
#pragma once

#include <functional>
#include <vector>

namespace blocksim {

class OutputRootCheck {
 public:
  // Per function: +1 rising only, -1 falling only, 0 both.
  void start(std::vector<int> directions);
  bool active() const { return !directions_.empty(); }
  size_t size() const { return directions_.size(); }
  // The surfaces at a restart: the signs the next check compares with (none for a
  // function exactly zero there, the event just handled).
  void restart(const double* g);
  // The surfaces at an output time without a crossing: the signs the next check
  // compares with (a function exactly zero keeps its last sign).
  void accept(const double* g);
  // Per function the crossing from the accepted signs to g: +1 rising, -1 falling, 0
  // none (or one its direction does not count). True if any.
  bool crossings(const double* g, int* found) const;
  // The first time in (t_lo, t_hi] at which some function of `found` has its new sign,
  // to within `tol`, and the crossings there. `surfaces(t, g)` evaluates the functions
  // at t on the interpolant. g(t_hi) has the crossings `found`; t_lo has the accepted signs.
  double locate(double t_lo, double t_hi, double tol, const std::function<void(double, double*)>& surfaces,
                int* found);

 private:
  std::vector<int> directions_;
  std::vector<double> sign_;  // +1, -1, or 0 while unknown (zero since the restart)
  std::vector<double> g_mid_;
  std::vector<int> mid_found_;
};

}  // namespace blocksim
