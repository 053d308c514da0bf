// CVODE backend: BDF with Newton iteration and a dense direct linear solver (stiff
// default), or Adams with fixed-point iteration. Relative tolerance rtol; absolute
// tolerance per state = atol * nominal magnitude of that state, so a pressure in Pa
// and a friction bristle deflection in m are both controlled to the same relative
// precision. Output values come from CVODE's interpolant (CV_NORMAL), steps are
// never shortened to hit output times; stop times end each smooth segment.
// CVODE's last step before a stop time lands on it to within rounding (often
// exactly on it, sometimes an ulp past), so the right-hand side is handed at most
// the largest time below the stop: a segment sees its sources' left limits, never
// the value after the edge it ends on (the next segment starts from the right one).
// Events: when the problem has zero-crossing functions, CVodeRootInit (after CVodeInit;
// CVodeReInit keeps it) with each function's direction (CVodeSetRootDirection), and a
// CV_ROOT_RETURN ends the advance early at the root, CVodeGetRootInfo saying which.
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/error.h"
#include "framework/solver.h"
#include "framework/sundials_support.h"

namespace blocksim {
namespace {

namespace ss = sundials_support;

struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
struct NonlinearSolverDeleter {
  void operator()(_generic_SUNNonlinearSolver* s) const { SUNNonlinSolFree(s); }
};

class CvodeSolver : public Solver {
 public:
  CvodeSolver(const SolverOptions& o, OdeProblem& p) : options_(o), problem_(p), n_(p.size()) {
    bdf_ = o.method == "cvode-bdf";
    y_.reset(N_VNew_Serial(n_, ctx_));
    ss::check_created(y_.get(), "N_VNew_Serial");
    scratch_.reset(N_VNew_Serial(n_, ctx_));
    ss::check_created(scratch_.get(), "N_VNew_Serial");
  }

  void reset(double t, const double* x) override {
    std::copy(x, x + n_, N_VGetArrayPointer(y_.get()));
    if (!mem_) {
      create(t);
    } else {
      accumulate();
      ++carried_.restarts;
      check(CVodeReInit(mem_.get(), t, y_.get()), "CVodeReInit", t);
    }
    t_ = t;
  }

  void advance(double t_out, double t_stop, double* x) override {
    check(CVodeSetStopTime(mem_.get(), t_stop), "CVodeSetStopTime", t_);
    t_left_ = std::nextafter(t_stop, -std::numeric_limits<double>::infinity());
    double t_reached = t_;
    int flag = CVode(mem_.get(), t_out, y_.get(), &t_reached, CV_NORMAL);
    if (flag < 0) fail(flag, t_reached);
    t_ = t_reached;
    at_root_ = flag == CV_ROOT_RETURN;
    if (at_root_) check(CVodeGetRootInfo(mem_.get(), roots_found_.data()), "CVodeGetRootInfo", t_);
    std::copy(N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(y_.get()) + n_, x);
  }

  bool locates_roots() const override { return true; }
  bool at_root() const override { return at_root_; }
  double root_time() const override { return t_; }
  const std::vector<int>& roots_found() const override { return roots_found_; }


  SolverStats stats() const override {
    SolverStats s = carried_;
    s += current();
    return s;
  }

  std::string name() const override { return options_.method; }

 private:
  static int rhs(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeSolver*>(user);
    return self->problem_.rhs(std::min(t, self->t_left_), N_VGetArrayPointer(y),
                              N_VGetArrayPointer(ydot));
  }

  static int root_functions(double t, N_Vector y, double* g, void* user) {
    auto* self = static_cast<CvodeSolver*>(user);
    return self->problem_.roots(std::min(t, self->t_left_), N_VGetArrayPointer(y), g);
  }

  // SUNDIALS would print to stderr; keep the text for the exception instead.
  static void on_error(int, const char*, const char*, char* msg, void* user) {
    static_cast<CvodeSolver*>(user)->last_message_ = msg ? msg : "";
  }

  void check(int flag, const char* call, double t) {
    ss::check(flag, call, t, CVodeGetReturnFlagName, last_message_);
  }

  void create(double t) {
    mem_.reset(CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, ctx_));
    ss::check_created(mem_.get(), "CVodeCreate");
    check(CVodeSetErrHandlerFn(mem_.get(), on_error, this), "CVodeSetErrHandlerFn", t);
    check(CVodeInit(mem_.get(), rhs, t, y_.get()), "CVodeInit", t);
    check(CVodeSetUserData(mem_.get(), this), "CVodeSetUserData", t);
    atol_.reset(N_VNew_Serial(n_, ctx_));
    ss::check_created(atol_.get(), "N_VNew_Serial");
    double atol = options_.atol > 0 ? options_.atol : options_.rtol;
    const auto& nominal = problem_.nominals();
    for (int i = 0; i < n_; ++i) N_VGetArrayPointer(atol_.get())[i] = atol * nominal[i];
    check(CVodeSVtolerances(mem_.get(), options_.rtol, atol_.get()), "CVodeSVtolerances", t);
    check(CVodeSetMaxNumSteps(mem_.get(), options_.max_steps), "CVodeSetMaxNumSteps", t);
    if (options_.max_step > 0)
      check(CVodeSetMaxStep(mem_.get(), options_.max_step), "CVodeSetMaxStep", t);
    if (const int nr = problem_.num_roots(); nr > 0) {
      check(CVodeRootInit(mem_.get(), nr, root_functions), "CVodeRootInit", t);
      std::vector<int> directions = problem_.root_directions();
      directions.resize(static_cast<size_t>(nr), 0);
      check(CVodeSetRootDirection(mem_.get(), directions.data()), "CVodeSetRootDirection", t);
      // A function that is zero at a restart (the event just handled) is normal.
      check(CVodeSetNoInactiveRootWarn(mem_.get()), "CVodeSetNoInactiveRootWarn", t);
      roots_found_.assign(static_cast<size_t>(nr), 0);
    }
    if (bdf_) {
      matrix_.reset(SUNDenseMatrix(n_, n_, ctx_));
      ss::check_created(matrix_.get(), "SUNDenseMatrix");
      linear_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), ctx_));
      ss::check_created(linear_.get(), "SUNLinSol_Dense");
      check(CVodeSetLinearSolver(mem_.get(), linear_.get(), matrix_.get()), "CVodeSetLinearSolver", t);
    } else {
      // Adams for non-stiff problems: fixed-point iteration needs no Jacobian.
      nonlinear_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx_));
      ss::check_created(nonlinear_.get(), "SUNNonlinSol_FixedPoint");
      check(CVodeSetNonlinearSolver(mem_.get(), nonlinear_.get()), "CVodeSetNonlinearSolver", t);
    }
  }

  SolverStats current() const {
    SolverStats s;
    if (!mem_) return s;
    long v = 0;
    CVodeGetNumSteps(mem_.get(), &v), s.steps = v;
    CVodeGetNumRhsEvals(mem_.get(), &v), s.rhs_evals = v;
    CVodeGetNumErrTestFails(mem_.get(), &v), s.error_test_failures = v;
    CVodeGetNumNonlinSolvConvFails(mem_.get(), &v), s.nonlinear_failures = v;
    if (!roots_found_.empty()) CVodeGetNumGEvals(mem_.get(), &v), s.root_evals = v;
    if (bdf_) {
      CVodeGetNumJacEvals(mem_.get(), &v), s.jac_evals = v;
      long fe_ls = 0;  // difference-quotient Jacobian rhs calls count as rhs work
      CVodeGetNumLinRhsEvals(mem_.get(), &fe_ls);
      s.rhs_evals += fe_ls;
    }
    return s;
  }

  // CVodeReInit zeroes CVODE's counters; keep the totals.
  void accumulate() { carried_ += current(); }

  [[noreturn]] void fail(int flag, double t_reached) {
    double t = t_reached;
    CVodeGetCurrentTime(mem_.get(), &t);
    std::ostringstream detail;
    if (!last_message_.empty()) detail << last_message_;
    // The state that dominates the local error test tells the user where to look.
    if (CVodeGetErrWeights(mem_.get(), scratch_.get()) >= 0) {
      Vector_ ele(N_VNew_Serial(n_, ctx_));
      if (ele && CVodeGetEstLocalErrors(mem_.get(), ele.get()) >= 0) {
        const double* w = N_VGetArrayPointer(scratch_.get());
        const double* e = N_VGetArrayPointer(ele.get());
        int worst = -1;
        double worst_value = -1;
        for (int i = 0; i < n_; ++i)
          if (std::abs(w[i] * e[i]) > worst_value) worst = i, worst_value = std::abs(w[i] * e[i]);
        if (worst >= 0)
          detail << (detail.tellp() > 0 ? "; " : "") << "largest weighted local error in state '"
                 << problem_.state_names()[worst] << "' (" << worst_value << ")";
      }
    }
    ss::check(flag, "CVode", t, CVodeGetReturnFlagName, detail.str());
    throw SolverError(t, "CVode failed");  // unreachable: check throws for flag < 0
  }

  using Vector_ = ss::Vector;
  SolverOptions options_;
  OdeProblem& problem_;
  int n_;
  bool bdf_ = true;
  double t_ = 0;
  double t_left_ = std::numeric_limits<double>::infinity();  // see the file comment
  sundials::Context ctx_;
  ss::Vector y_, atol_, scratch_;
  ss::Matrix matrix_;
  ss::LinearSolver linear_;
  std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter> nonlinear_;
  std::unique_ptr<void, CvodeDeleter> mem_;  // declared last: freed first
  SolverStats carried_;
  std::string last_message_;
  bool at_root_ = false;
  std::vector<int> roots_found_;  // CVodeGetRootInfo of the last root
};

}  // namespace

std::unique_ptr<Solver> make_cvode_solver(const SolverOptions& options, OdeProblem& problem) {
  return std::make_unique<CvodeSolver>(options, problem);
}

}  // namespace blocksim
