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
// controlled to the same relative precision. Output values come from CVODE's interpolant (CV_NORMAL), steps are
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
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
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
#include "framework/solvers/sparsity_pattern.h"
#include "framework/solvers/backends.h"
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

class CvodeSolver : public RootLocatingSolver {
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
    t_ = t;
  }

  void advance(double t_out, double t_stop, double* x) override {
    check(CVodeSetStopTime(mem_.get(), t_stop), "CVodeSetStopTime", t_);
    t_left_ = std::nextafter(t_stop, -std::numeric_limits<double>::infinity());
    double t_reached = t_;
    int flag = CVode(mem_.get(), t_out, y_.get(), &t_reached, CV_NORMAL);
    if (flag < 0) fail(flag, t_reached);
    t_ = t_reached;
    stopped(flag == CV_ROOT_RETURN, t_);
    if (at_root()) check(CVodeGetRootInfo(mem_.get(), roots_found_.data()), "CVodeGetRootInfo", t_);
    std::copy(N_VGetArrayPointer(y_.get()), N_VGetArrayPointer(y_.get()) + n_, x);
  }

  SolverStats stats() const override {
    SolverStats s = carried_;
    s += current();
    s.rhs_evals += fd_rhs_evals_;  // the coloured Jacobian's, which CVODE does not count
    s.jac_seconds = jac_seconds_;
    return s;
  }

  std::string name() const override { return std::string(name_of(options_.method)); }
  std::string linear_solver() const override { return bdf_ ? std::string(name_of(linear_kind_)) : ""; }
  std::string jacobian() const override { return bdf_ ? std::string(name_of(jacobian_kind_)) : ""; }

 private:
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
      matrix_.reset(SUNSparseMatrix(n_, n_, p.nonzeros(), CSC_MAT, ctx_));
      ss::check_created(matrix_.get(), "SUNSparseMatrix");
      linear_.reset(SUNLinSol_KLU(y_.get(), matrix_.get(), ctx_));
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
