// CVODE backend: BDF with Newton iteration and a direct linear solver (stiff
// default), or Adams with fixed-point iteration. BDF's linear solver is dense
// (CVODE's own difference-quotient Jacobian, one right-hand side per state), band
// (bandwidths from the model's Jacobian pattern, CVODE's banded difference
// quotients), or KLU on a compressed-sparse-column matrix filled by the coloured
// finite-difference Jacobian of framework/solvers/sparsity_pattern.h (one right-hand side
// per colour, with the increments CVODE's own difference quotients use); `auto`
// takes KLU for a large sparse model and dense otherwise (solver.h).
// The Jacobian is analytic instead (framework/jacobian/analytic_jacobian.h, through
// CVodeSetJacFn, scattered from the pattern's CSC values into the dense, band or
// sparse matrix) when the options ask for it or say `auto` and the problem has one.
// Relative tolerance rtol; absolute tolerance per state = atol * nominal magnitude of
// that state, so a pressure in Pa and a friction bristle deflection in m are both
// controlled to the same relative precision. CVODE steps in CV_ONE_STEP mode and the
// output values come from its interpolant over the last step (CVodeGetDky): steps are
// never shortened to hit output times, and the roots are checked over each step, not
// again at every output time; stop times end each smooth segment.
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
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/module.h"
#include "framework/solvers/sparsity_pattern.h"
#include "framework/solvers/backends.h"
#include "framework/solvers/klu_linear_solver.h"
#include "framework/solvers/step_observer.h"
#include "framework/solvers/output_root_check.h"
#include "framework/solvers/sundials_support.h"

namespace blocksim {
namespace {

namespace ss = sundials_support;

struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
struct NonlinearSolverDeleter {
  void operator()(_generic_SUNNonlinearSolver* s) const { SUNNonlinSolFree(s); }
};

class CvodeSolver : public RootLocatingSolver, public StepReporter {
 public:
  CvodeSolver(const SolverOptions& o, OdeProblem& p) : options_(o), problem_(p), n_(p.size()) {
    bdf_ = o.method == SolverMethod::CvodeBdf;
    if (bdf_) {
      linear_kind_ = o.linear_solver;
      if (linear_kind_ == LinearSolverKind::Auto) {
        // A problem without a pattern counts as dense.
        const SparsityPattern* pat = n_ >= kAutoSparseStates ? problem_.jacobian_pattern() : nullptr;
        const bool sparse = pat && pat->nonzeros() <= kAutoSparseFill * static_cast<double>(n_) * n_;
        linear_kind_ = sparse ? LinearSolverKind::Klu : LinearSolverKind::Dense;
      }
      jacobian_kind_ = JacobianKind::Fd;
      if (o.jacobian != JacobianKind::Fd) {
        const std::string why = problem_.analytic_jacobian_unavailable();
        if (why.empty()) jacobian_kind_ = JacobianKind::Analytic;
        else if (o.jacobian == JacobianKind::Analytic)
          throw InputError("jacobian 'analytic' is not available: " + why + " (use 'auto' or 'fd')");
      }
    }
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
    t_ = t_step_ = t;
    held_root_ = false;
    t_left_ = std::numeric_limits<double>::infinity();  // until advance sets the next stop
    if (output_check_.active()) {
      surfaces_at(t, x, g_.data());
      output_check_.restart(g_.data());
      t_checked_ = t;
    }
    // CVODE forgets a stop time once it has stopped there: set it again.
    t_stop_ = std::numeric_limits<double>::quiet_NaN();
  }

  // CVODE steps in CV_ONE_STEP mode; the state at t_out comes from its interpolant
  // over the last step (CVodeGetDky), so an output time inside a step costs no root
  // check and no CVODE call. A root located in a step that passed t_out is held back
  // (root_time_, root_y_) until the output times before it are written.
  void advance(double t_out, double t_stop, double* x) override {
    if (t_stop != t_stop_) {
      check(CVodeSetStopTime(mem_.get(), t_stop), "CVodeSetStopTime", t_);
      t_stop_ = t_stop;
      t_left_ = std::nextafter(t_stop, -std::numeric_limits<double>::infinity());
    }
    // max_steps bounds each advance, as CV_NORMAL's mxstep bounds each call.
    for (long steps = 0; !held_root_ && t_step_ < t_out; ++steps) {
      if (steps == options_.max_steps) {
        std::ostringstream why;
        why << "at t = " << t_step_ << ", mxstep steps (" << options_.max_steps << ") taken before reaching tout";
        last_message_ = why.str();
        fail(CV_TOO_MUCH_WORK, t_step_);
      }
      throw_if_interrupted();  // a stop request ends the run at the next step (framework/interrupt.h)
      take_step(t_stop);
    }
    if (held_root_ && held_root_time_ <= t_out) {
      held_root_ = false;
      t_ = held_root_time_;
      stopped(true, t_);
      std::copy(root_y_.begin(), root_y_.end(), x);
      return;
    }
    t_ = t_out;
    stopped(false, t_);
    interpolate(t_out, x);
    if (output_check_.active()) check_output_time(t_out, x);
  }

  SolverStats stats() const override {
    SolverStats s = carried_;
    s += current();
    s.rhs_evals += fd_rhs_evals_;  // the coloured Jacobian's, which CVODE does not count
    s.root_evals += own_root_evals_;  // at output times and restarts
    s.jac_seconds = jac_seconds_;
    return s;
  }

  std::string name() const override { return std::string(name_of(options_.method)); }
  std::string linear_solver() const override { return bdf_ ? std::string(name_of(linear_kind_)) : ""; }
  std::string jacobian() const override { return bdf_ ? std::string(name_of(jacobian_kind_)) : ""; }

 private:
  // The state at t inside CVODE's last step.
  void interpolate(double t, double* x) {
    if (t == t_step_) {
      std::copy(N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(y_.get()) + n_, x);
      return;
    }
    check(CVodeGetDky(mem_.get(), t, 0, scratch_.get()), "CVodeGetDky", t);
    std::copy(N_VGetArrayPointer(scratch_.get()), N_VGetArrayPointer(scratch_.get()) + n_, x);
  }

  void surfaces_at(double t, const double* x, double* g) {
    ++own_root_evals_;
    if (problem_.roots(std::min(t, t_left_), x, g) != 0) throw SolverError(t, "the zero-crossing functions failed");
  }

  // The surfaces at the output time t (output_root_check.h; the row recorded next
  // reuses the outputs they computed). A crossing there that the steps did not report
  // is located on the interpolant, from the last check (or the last step's start, if
  // later), and returned as a root; a root CVODE holds beyond it is dropped (the
  // restart finds it again).
  void check_output_time(double t, double* x) {
    surfaces_at(t, x, g_.data());
    if (!output_check_.crossings(g_.data(), found_.data())) {
      output_check_.accept(g_.data());
      t_checked_ = t;
      return;
    }
    double h = 0;
    check(CVodeGetLastStep(mem_.get(), &h), "CVodeGetLastStep", t);
    double t_lo = std::max(t_checked_, t_step_ - h);
    std::vector<double>& x_at = root_y_;
    x_at.resize(static_cast<size_t>(n_));
    const auto surfaces = [&](double tm, double* g) {
      interpolate(tm, x_at.data());
      surfaces_at(tm, x_at.data(), g);
    };
    // A sign already changed at the step's start changed in an earlier step (between
    // checks): the earliest time the interpolant reaches is where it is reported.
    double t_root = t;
    bool before_step = false;
    if (t_lo > t_checked_) {
      surfaces(t_lo, g_.data());
      before_step = output_check_.crossings(g_.data(), found_.data());
      if (!before_step) surfaces(t, g_.data()), output_check_.crossings(g_.data(), found_.data());
    }
    const double tol = 100 * DBL_EPSILON * (std::abs(t) + std::abs(h));
    if (before_step) t_root = t_lo;
    else if (t_lo < t) t_root = output_check_.locate(t_lo, t, tol, surfaces, found_.data());
    interpolate(t_root, x);
    std::copy(found_.begin(), found_.end(), roots_found_.begin());
    held_root_ = false;
    t_ = t_root;
    stopped(true, t_root);
  }

  // One CVODE step towards t_stop. y_ then holds the state at its end (t_step_); at a
  // root, the root's state is kept in root_y_ and the root held back.
  void take_step(double t_stop) {
    double t_reached = t_step_;
    const double t_start = t_step_;
    const int flag = CVode(mem_.get(), t_stop, y_.get(), &t_reached, CV_ONE_STEP);
    if (flag < 0) fail(flag, t_reached);
    // The step's interpolant is CVODE's until the next call: the observer reads it now,
    // up to the root where there is one (the rest of the step is not the solution).
    if (step_observer_) step_observer_->step_accepted(t_start, flag == CV_TSTOP_RETURN ? t_stop : t_reached, dense_);
    if (flag == CV_ROOT_RETURN) {
      check(CVodeGetRootInfo(mem_.get(), roots_found_.data()), "CVodeGetRootInfo", t_reached);
      held_root_ = true;
      held_root_time_ = t_reached;
      const double* y = N_VGetArrayPointer(y_.get());
      root_y_.assign(y, y + n_);
      // The step itself ended later: its end state, for the output times before the root.
      check(CVodeGetCurrentTime(mem_.get(), &t_step_), "CVodeGetCurrentTime", t_reached);
      check(CVodeGetDky(mem_.get(), t_step_, 0, y_.get()), "CVodeGetDky", t_step_);
      return;
    }
    t_step_ = flag == CV_TSTOP_RETURN ? t_stop : t_reached;
  }

  static int rhs(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeSolver*>(user);
    return self->problem_.rhs(std::min(t, self->t_left_), N_VGetArrayPointer(y),
                              N_VGetArrayPointer(ydot));
  }

  static int sparse_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector tmp1,
                             N_Vector, N_Vector) {
    return static_cast<CvodeSolver*>(user)->fill_sparse_jacobian(t, y, fy, J, tmp1);
  }

  // The coloured difference quotients into the CSC matrix. Increments as CVODE's
  // own (cvLsDenseDQJac): max(sqrt(eps) |y_j|, min_inc / ewt_j) with min_inc =
  // 1000 |h| eps n ||f||_wrms, so the dense and the KLU runs see the same Jacobian
  // up to rounding. SUNMatZero has cleared the index arrays: they are written anew.
  int fill_sparse_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix J, N_Vector ewt) {
    const auto start = std::chrono::steady_clock::now();
    const int code = coloured_differences(t, y, fy, J, ewt);
    jac_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return code;
  }

  int coloured_differences(double t, N_Vector y, N_Vector fy, SUNMatrix J, N_Vector ewt) {
    if (CVodeGetErrWeights(mem_.get(), ewt) < 0) return -1;
    double h = 0;
    CVodeGetCurrentStep(mem_.get(), &h);
    const double* yv = N_VGetArrayPointer(y);
    const double* w = N_VGetArrayPointer(ewt);
    const double srur = std::sqrt(DBL_EPSILON);
    const double fnorm = N_VWrmsNorm(fy, ewt);
    const double min_inc = fnorm != 0 ? 1000.0 * std::abs(h) * DBL_EPSILON * n_ * fnorm : 1.0;
    for (int j = 0; j < n_; ++j) increments_[j] = std::max(srur * std::abs(yv[j]), min_inc / w[j]);
    const double t_eval = std::min(t, t_left_);
    int code = coloured_->evaluate(
        [&](const double* x, double* dx) {
          ++fd_rhs_evals_;
          return problem_.rhs(t_eval, x, dx);
        },
        yv, N_VGetArrayPointer(fy), increments_.data(), SM_DATA_S(J));
    std::copy(col_start_.begin(), col_start_.end(), SM_INDEXPTRS_S(J));
    std::copy(row_index_.begin(), row_index_.end(), SM_INDEXVALS_S(J));
    return code;
  }

  static int analytic_jacobian(double t, N_Vector y, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector,
                               N_Vector) {
    return static_cast<CvodeSolver*>(user)->fill_analytic_jacobian(t, y, J);
  }

  // The model's values on its pattern, then into the matrix CVODE zeroed: the sparse
  // one takes them as they are, dense and band element by element (the band matrix's
  // bandwidths come from the same pattern, so every entry fits).
  int fill_analytic_jacobian(double t, N_Vector y, SUNMatrix J) {
    const auto start = std::chrono::steady_clock::now();
    const SparsityPattern& p = pattern();
    const bool sparse = linear_kind_ == LinearSolverKind::Klu;
    double* values = sparse ? SM_DATA_S(J) : jacobian_values_.data();
    const int code = problem_.analytic_jacobian(std::min(t, t_left_), N_VGetArrayPointer(y), values);
    if (code == 0) {
      if (sparse) {
        std::copy(col_start_.begin(), col_start_.end(), SM_INDEXPTRS_S(J));
        std::copy(row_index_.begin(), row_index_.end(), SM_INDEXVALS_S(J));
      } else {
        const bool band = linear_kind_ == LinearSolverKind::Band;
        for (int j = 0; j < n_; ++j)
          for (int k = p.col_start[j]; k < p.col_start[j + 1]; ++k) {
            if (band) SM_ELEMENT_B(J, p.rows[k], j) = values[k];
            else SM_ELEMENT_D(J, p.rows[k], j) = values[k];
          }
      }
    }
    jac_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return code;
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
      std::vector<int> directions = start_roots(nr, problem_.root_directions());
      check(CVodeSetRootDirection(mem_.get(), directions.data()), "CVodeSetRootDirection", t);
      output_check_.start(directions);
      g_.assign(static_cast<size_t>(nr), 0.0);
      found_.assign(static_cast<size_t>(nr), 0);
      // A function that is zero at a restart (the event just handled) is normal.
      check(CVodeSetNoInactiveRootWarn(mem_.get()), "CVodeSetNoInactiveRootWarn", t);
    }
    if (bdf_) {
      set_linear_solver(t);
    } else {
      // Adams for non-stiff problems: fixed-point iteration needs no Jacobian.
      nonlinear_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx_));
      ss::check_created(nonlinear_.get(), "SUNNonlinSol_FixedPoint");
      check(CVodeSetNonlinearSolver(mem_.get(), nonlinear_.get()), "CVodeSetNonlinearSolver", t);
    }
  }

  // The pattern the model declares, or all of it when it declares none.
  const SparsityPattern& pattern() {
    if (const SparsityPattern* p = problem_.jacobian_pattern()) return *p;
    if (!dense_pattern_) dense_pattern_ = SparsityPattern::dense(n_);
    return *dense_pattern_;
  }

  void set_linear_solver(double t) {
    if (linear_kind_ == LinearSolverKind::Dense) {
      matrix_.reset(SUNDenseMatrix(n_, n_, ctx_));
      ss::check_created(matrix_.get(), "SUNDenseMatrix");
      linear_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), ctx_));
      ss::check_created(linear_.get(), "SUNLinSol_Dense");
    } else if (linear_kind_ == LinearSolverKind::Band) {
      const SparsityPattern& p = pattern();
      matrix_.reset(SUNBandMatrix(n_, p.upper_bandwidth(), p.lower_bandwidth(), ctx_));
      ss::check_created(matrix_.get(), "SUNBandMatrix");
      linear_.reset(SUNLinSol_Band(y_.get(), matrix_.get(), ctx_));
      ss::check_created(linear_.get(), "SUNLinSol_Band");
    } else {
      if (jacobian_kind_ == JacobianKind::Fd) coloured_.emplace(pattern());
      const SparsityPattern& p = pattern();
      col_start_.assign(p.col_start.begin(), p.col_start.end());
      row_index_.assign(p.rows.begin(), p.rows.end());
      increments_.assign(n_, 0.0);
      const auto& klu = load_module<KluModule>("klu", "the KLU sparse linear solver");
      matrix_.reset(klu.csc_matrix(n_, p.nonzeros(), ctx_));
      ss::check_created(matrix_.get(), "SUNSparseMatrix");
      linear_.reset(klu.solver(y_.get(), matrix_.get(), ctx_));
      ss::check_created(linear_.get(), "SUNLinSol_KLU");
    }
    check(CVodeSetLinearSolver(mem_.get(), linear_.get(), matrix_.get()), "CVodeSetLinearSolver", t);
    if (jacobian_kind_ == JacobianKind::Analytic) {
      if (linear_kind_ != LinearSolverKind::Klu) jacobian_values_.assign(static_cast<size_t>(pattern().nonzeros()), 0.0);
      check(CVodeSetJacFn(mem_.get(), analytic_jacobian), "CVodeSetJacFn", t);
    } else if (coloured_) {
      check(CVodeSetJacFn(mem_.get(), sparse_jacobian), "CVodeSetJacFn", t);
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
  double t_stop_ = std::numeric_limits<double>::quiet_NaN();  // the stop time CVODE has
  double t_step_ = 0;  // where CVODE's last step ended: y_ holds the state there
  // The last step's interpolant, for the step observer.
  struct Dense : DenseOutput {
    explicit Dense(CvodeSolver* s) : solver(s) {}
    CvodeSolver* solver;
    void state_at(double t, double* x) const override {
      solver->check(CVodeGetDky(solver->mem_.get(), t, 0, solver->scratch_.get()), "CVodeGetDky", t);
      const double* v = N_VGetArrayPointer(solver->scratch_.get());
      std::copy(v, v + solver->n_, x);
    }
  };
  Dense dense_{this};
  bool held_root_ = false;  // a root located past the output times asked for so far
  double held_root_time_ = 0;
  std::vector<double> root_y_;  // the state at the held root
  OutputRootCheck output_check_;  // the surfaces' signs at output times
  std::vector<double> g_;         // the surfaces at the output time checked
  std::vector<int> found_;        // their crossings (roots_found_ keeps CVODE's held root's)
  double t_checked_ = 0;          // the last output time (or restart) checked
  long own_root_evals_ = 0;       // surfaces evaluated here, not by CVODE
  sundials::Context ctx_;
  ss::Vector y_, atol_, scratch_;
  ss::Matrix matrix_;
  ss::LinearSolver linear_;
  LinearSolverKind linear_kind_ = LinearSolverKind::Auto;  // dense, band or klu (bdf only)
  JacobianKind jacobian_kind_ = JacobianKind::Fd;          // analytic or fd (bdf only)
  std::vector<double> jacobian_values_;  // analytic, dense and band: on the pattern
  double jac_seconds_ = 0;
  std::optional<SparsityPattern> dense_pattern_;
  std::optional<ColouredJacobian> coloured_;  // klu only
  std::vector<sunindextype> col_start_, row_index_;
  std::vector<double> increments_;
  long fd_rhs_evals_ = 0;
  std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter> nonlinear_;
  std::unique_ptr<void, CvodeDeleter> mem_;  // declared last: freed first
  SolverStats carried_;
  std::string last_message_;
};

}  // namespace

std::unique_ptr<Solver> make_cvode_solver(const SolverOptions& options, OdeProblem& problem) {
  return std::make_unique<CvodeSolver>(options, problem);
}

}  // namespace blocksim
