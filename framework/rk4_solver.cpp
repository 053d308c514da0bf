// Classical fourth-order Runge-Kutta with a fixed step. Each advance splits the
// interval to the next output time into equal steps no longer than `fixed_step`,
// so output and stop times are hit exactly. A step that ends on a stop time (a
// source's edge) evaluates its last stage just before it, as CVODE does: the
// segment sees the left limit, the next one starts from the right limit.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/error.h"
#include "framework/solver.h"

namespace blocksim {
namespace {

class Rk4Solver : public Solver {
 public:
  Rk4Solver(const SolverOptions& o, OdeProblem& p)
      : problem_(p), h_max_(o.fixed_step), n_(p.size()), x_(n_), k1_(n_), k2_(n_), k3_(n_),
        k4_(n_), tmp_(n_) {
    if (!(h_max_ > 0)) throw InputError("rk4 needs a fixed step > 0");
  }

  void reset(double t, const double* x) override {
    t_ = t;
    x_.assign(x, x + n_);
    if (started_) ++stats_.restarts;
    started_ = true;
  }

  void advance(double t_out, double t_stop, double* x) override {
    t_left_ = std::nextafter(t_stop, -std::numeric_limits<double>::infinity());
    double span = t_out - t_;
    if (span > 0) {
      long steps = static_cast<long>(std::ceil(span / h_max_ - 1e-9));
      double h = span / static_cast<double>(steps);
      for (long s = 0; s < steps; ++s) step(t_ + h * static_cast<double>(s), h);
      t_ = t_out;
    }
    std::copy(x_.begin(), x_.end(), x);
  }

  SolverStats stats() const override { return stats_; }
  std::string name() const override { return "rk4"; }

 private:
  void eval(double t, const std::vector<double>& x, std::vector<double>& k) {
    ++stats_.rhs_evals;
    // t + h may also round past the stop: either way the edge is not crossed here.
    if (problem_.rhs(std::min(t, t_left_), x.data(), k.data()) != 0) {
      std::ostringstream s;
      s << "rk4: the right-hand side failed at t = " << t;
      throw SolverError(t, s.str());
    }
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

  OdeProblem& problem_;
  double h_max_;
  int n_;
  double t_ = 0;
  double t_left_ = 0;  // largest time this segment may evaluate: just before its stop
  bool started_ = false;
  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
  SolverStats stats_;
};

}  // namespace

std::unique_ptr<Solver> make_rk4_solver(const SolverOptions& options, OdeProblem& problem) {
  return std::make_unique<Rk4Solver>(options, problem);
}

}  // namespace blocksim
