// Classical fourth-order Runge-Kutta with a fixed step. Each advance splits the
// interval to the next output time into equal steps no longer than `fixed_step`,
// so output and stop times are hit exactly. A step that ends on a stop time (a
// source's edge) evaluates its last stage just before it, as CVODE does: the
// segment sees the left limit, the next one starts from the right limit.
// Events: with zero-crossing functions, each step compares their signs at its two
// ends; a sign change (in a function's declared direction) is located by bisection
// on the length of a single RK4 step from the step's start, down to a few ulps of t,
// and the advance ends there, at the side past the root, as CVODE's does. A function
// that is zero at a restart counts only once it has left zero (CVODE does the same).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/error.h"
#include "framework/solvers/backends.h"
#include "framework/solvers/step_observer.h"

namespace blocksim {
namespace {

class Rk4Solver : public RootLocatingSolver, public StepReporter {
 public:
  Rk4Solver(const SolverOptions& o, OdeProblem& p)
      : problem_(p), h_max_(o.fixed_step), n_(p.size()), nr_(p.num_roots()), x_(n_), k1_(n_), k2_(n_),
        k3_(n_), k4_(n_), tmp_(n_), x0_(n_), g_lo_(nr_), g_(nr_) {
    if (!(h_max_ > 0)) throw InputError("rk4 needs a fixed step > 0");
    directions_ = start_roots(nr_, p.root_directions());
  }

  void reset(double t, const double* x) override {
    t_ = t;
    x_.assign(x, x + n_);
    if (started_) ++stats_.restarts;
    started_ = true;
    t_left_ = t;
    if (nr_ > 0) eval_roots(t, x_, g_lo_);
  }

  void advance(double t_out, double t_stop, double* x) override {
    t_left_ = std::nextafter(t_stop, -std::numeric_limits<double>::infinity());
    stopped(false, t_);
    double span = t_out - t_;
    if (span > 0) {
      const double wanted = std::ceil(span / h_max_ - 1e-9);
      // validate() bounds the steps of a run; this guards the cast for any other caller.
      if (!(wanted <= 1e12)) throw SolverError(t_, "rk4: the fixed step is too small for the interval (too many steps)");
      long steps = std::max(1L, static_cast<long>(wanted));
      double h = span / static_cast<double>(steps);
      const double t_start = t_;
      for (long s = 0; s < steps && !at_root(); ++s) {
        const double ts = t_start + h * static_cast<double>(s);
        if (nr_ > 0 || step_observer_) x0_ = x_;
        step(ts, h);
        if (nr_ > 0 && check_roots(ts, h)) {
          report_step_to_root(ts);
          continue;
        }
        report_step(ts, h);
      }
      if (!at_root()) t_ = t_out;
    }
    std::copy(x_.begin(), x_.end(), x);
  }

  SolverStats stats() const override { return stats_; }
  std::string name() const override { return "rk4"; }

 private:
  // SolverError "rk4: the WHAT failed at t = T" unless the problem's call succeeded.
  static void require_success(int flag, const char* what, double t) {
    if (flag == 0) return;
    std::ostringstream s;
    s << "rk4: the " << what << " failed at t = " << t;
    throw SolverError(t, s.str());
  }

  void eval_roots(double t, const std::vector<double>& x, std::vector<double>& g) {
    ++stats_.root_evals;
    require_success(problem_.roots(std::min(t, t_left_), x.data(), g.data()), "zero-crossing functions", t);
  }

  // Direction of a crossing of function i between values a (earlier) and b, or 0.
  int crossing(size_t i, double a, double b) const {
    const int dir = a < 0 && b >= 0 ? 1 : a > 0 && b <= 0 ? -1 : 0;
    return dir != 0 && (directions_[i] == 0 || directions_[i] == dir) ? dir : 0;
  }
  bool any_crossing(const std::vector<double>& g) const {
    for (size_t i = 0; i < g.size(); ++i)
      if (crossing(i, g_lo_[i], g[i]) != 0) return true;
    return false;
  }

  // After the step (ts, h) from x0_ to x_: locate the first crossing, if any. Returns
  // true (x_, t_ at the root, roots_found_ set) when there is one; else moves g_lo_ on.
  bool check_roots(double ts, double h) {
    eval_roots(ts + h, x_, g_);
    if (!any_crossing(g_)) {
      // A function leaving zero starts counting from its first nonzero value.
      g_lo_ = g_;
      return false;
    }
    double lo = 0, hi = 1;
    std::vector<double> x_hi = x_, g_hi = g_;
    const double resolution = 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(ts + h));
    for (int k = 0; k < 200 && (hi - lo) * h > resolution; ++k) {
      const double mid = 0.5 * (lo + hi);
      x_ = x0_;
      step(ts, mid * h);
      --stats_.steps;  // the trial steps of the search are not steps of the solution
      eval_roots(ts + mid * h, x_, g_);
      if (any_crossing(g_)) hi = mid, x_hi = x_, g_hi = g_;
      else lo = mid;
    }
    x_ = x_hi;
    t_ = hi == 1 ? ts + h : ts + hi * h;
    for (size_t i = 0; i < roots_found_.size(); ++i) roots_found_[i] = crossing(i, g_lo_[i], g_hi[i]);
    stopped(true, t_);
    return true;
  }

  void eval(double t, const std::vector<double>& x, std::vector<double>& k) {
    ++stats_.rhs_evals;
    // t + h may also round past the stop: either way the edge is not crossed here.
    require_success(problem_.rhs(std::min(t, t_left_), x.data(), k.data()), "right-hand side", t);
  }

  void step(double t, double h) {
    eval(t, x_, k1_);
    for (int i = 0; i < n_; ++i) tmp_[i] = x_[i] + 0.5 * h * k1_[i];
    eval(t + 0.5 * h, tmp_, k2_);
    for (int i = 0; i < n_; ++i) tmp_[i] = x_[i] + 0.5 * h * k2_[i];
    eval(t + 0.5 * h, tmp_, k3_);
    for (int i = 0; i < n_; ++i) tmp_[i] = x_[i] + h * k3_[i];
    eval(t + h, tmp_, k4_);
    for (int i = 0; i < n_; ++i) x_[i] += h / 6.0 * (k1_[i] + 2 * k2_[i] + 2 * k3_[i] + k4_[i]);
    ++stats_.steps;
  }

  // The step (ts, h) from x0_ with the stages k1_..k4_, to the step observer.
  void report_step(double ts, double h) {
    if (!step_observer_) return;
    dense_.t_start = ts;
    dense_.h = h;
    step_observer_->step_accepted(ts, ts + h, dense_);
  }
  // A step cut at a root: its stages again from x0_ over the shortened length, for
  // the interpolant (x_ keeps the bisection's state at the root).
  void report_step_to_root(double ts) {
    if (!step_observer_) return;
    const std::vector<double> at_root = x_;
    x_ = x0_;
    step(ts, t_ - ts);
    --stats_.steps;
    x_ = at_root;
    report_step(ts, t_ - ts);
  }

  // RK4's continuous extension of order 3 (E. Hairer, S. P. Norsett, G. Wanner,
  // "Solving Ordinary Differential Equations I", 2nd ed., section II.6, the dense
  // output of the classical method): with theta = (t - ts) / h,
  //   x(t) = x0 + h (b1 k1 + b2 (k2 + k3) + b4 k4),
  //   b1 = theta - 3 theta^2 / 2 + 2 theta^3 / 3,  b2 = theta^2 - 2 theta^3 / 3,
  //   b4 = -theta^2 / 2 + 2 theta^3 / 3   (theta = 1: the step's weights 1/6, 1/3, 1/6).
  struct Dense : DenseOutput {
    explicit Dense(const Rk4Solver* s) : solver(s) {}
    const Rk4Solver* solver;
    double t_start = 0, h = 0;
    void state_at(double t, double* x) const override {
      const double th = h > 0 ? (t - t_start) / h : 0.0;
      const double b1 = th - 1.5 * th * th + 2.0 / 3.0 * th * th * th;
      const double b2 = th * th - 2.0 / 3.0 * th * th * th;
      const double b4 = -0.5 * th * th + 2.0 / 3.0 * th * th * th;
      const Rk4Solver& s = *solver;
      for (int i = 0; i < s.n_; ++i)
        x[i] = s.x0_[i] + h * (b1 * s.k1_[i] + b2 * (s.k2_[i] + s.k3_[i]) + b4 * s.k4_[i]);
    }
  };

  OdeProblem& problem_;
  double h_max_;
  int n_;
  int nr_;
  double t_ = 0;
  double t_left_ = 0;  // largest time this segment may evaluate: just before its stop
  bool started_ = false;
  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
  std::vector<double> x0_, g_lo_, g_;  // step start, functions at it and at the step end
  std::vector<int> directions_;
  SolverStats stats_;
  Dense dense_{this};
};

}  // namespace

std::unique_ptr<Solver> make_rk4_solver(const SolverOptions& options, OdeProblem& problem) {
  return std::make_unique<Rk4Solver>(options, problem);
}

}  // namespace blocksim
