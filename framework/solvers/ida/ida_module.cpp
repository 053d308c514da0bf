// IDA backend (see framework/solvers/ida_solver.h). Set-up order as in the SUNDIALS examples:
// create, init, tolerances, id, linear solver; every return code goes through
// sundials_support::check, which names the call and the time.
#include <ida/ida.h>
#include <ida/ida_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/error.h"
#include "framework/solvers/ida_solver.h"
#include "framework/solvers/sundials_support.h"
#include "framework/module_entry.h"

namespace blocksim {
namespace {

namespace ss = sundials_support;

struct IdaDeleter {
  void operator()(void* mem) const { IDAFree(&mem); }
};

double* data(const ss::Vector& v) { return N_VGetArrayPointer(v.get()); }

class IdaSolver : public RootLocatingSolver {
 public:
  IdaSolver(const SolverOptions& o, DaeProblem& p)
      : options_(o), problem_(p), nx_(p.num_differential()), nz_(p.num_algebraic()), n_(nx_ + nz_) {
    for (ss::Vector* v : {&yy_, &yp_, &scratch_, &scratch2_}) {
      v->reset(N_VNew_Serial(n_, ctx_));
      ss::check_created(v->get(), "N_VNew_Serial");
    }
  }

  void reset(double t, const double* x) override {
    double* y = data(yy_);
    double* yp = data(yp_);
    std::copy(x, x + nx_, y);
    problem_.algebraic(y + nx_);
    // x' from the model at (t, x, z): F_x with x' = 0 is f itself. z' = 0; IDACalcIC
    // corrects both at the first advance.
    t_left_ = std::numeric_limits<double>::infinity();
    std::fill(yp, yp + n_, 0.0);
    if (problem_.residual(t, y, yp, data(scratch_)) == 0) std::copy(data(scratch_), data(scratch_) + nx_, yp);
    if (!mem_) {
      create(t);
    } else {
      accumulate();
      ++carried_.restarts;
      check(IDAReInit(mem_.get(), t, yy_.get(), yp_.get()), "IDAReInit", t);
    }
    t_ = t;
    need_ic_ = true;
  }

  void advance(double t_out, double t_stop, double* x) override {
    check(IDASetStopTime(mem_.get(), t_stop), "IDASetStopTime", t_);
    t_left_ = std::nextafter(t_stop, -std::numeric_limits<double>::infinity());
    if (need_ic_) {
      // tout1 only sets the direction and scale of the correction's pseudo-step.
      int flag = IDACalcIC(mem_.get(), IDA_YA_YDP_INIT, t_out);
      if (flag < 0) fail(flag, "IDACalcIC", t_, false);
      need_ic_ = false;
    }
    double t_reached = t_;
    int flag = IDASolve(mem_.get(), t_out, &t_reached, yy_.get(), yp_.get(), IDA_NORMAL);
    if (flag < 0) fail(flag, "IDASolve", t_reached, true);
    t_ = t_reached;
    stopped(flag == IDA_ROOT_RETURN, t_);
    if (at_root()) check(IDAGetRootInfo(mem_.get(), roots_found_.data()), "IDAGetRootInfo", t_);
    std::copy(data(yy_), data(yy_) + nx_, x);
    problem_.accept(t_, data(yy_));
  }

  SolverStats stats() const override {
    SolverStats s = carried_;
    s += current();
    return s;
  }

  std::string name() const override { return "ida"; }
  std::string linear_solver() const override { return "dense"; }
  std::string jacobian() const override { return "fd"; }  // IDA's own difference quotients

 private:
  static int residual(double t, N_Vector y, N_Vector yp, N_Vector f, void* user) {
    auto* self = static_cast<IdaSolver*>(user);
    return self->problem_.residual(std::min(t, self->t_left_), N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                                   N_VGetArrayPointer(f));
  }

  static int root_functions(double t, N_Vector y, N_Vector, double* g, void* user) {
    auto* self = static_cast<IdaSolver*>(user);
    return self->problem_.roots(std::min(t, self->t_left_), N_VGetArrayPointer(y), g);
  }

  // SUNDIALS would print to stderr; keep the text for the exception instead.
  static void on_error(int, const char*, const char*, char* msg, void* user) {
    static_cast<IdaSolver*>(user)->last_message_ = msg ? msg : "";
  }

  void check(int flag, const char* call, double t) { ss::check(flag, call, t, IDAGetReturnFlagName, last_message_); }

  void create(double t) {
    mem_.reset(IDACreate(ctx_));
    ss::check_created(mem_.get(), "IDACreate");
    check(IDASetErrHandlerFn(mem_.get(), on_error, this), "IDASetErrHandlerFn", t);
    check(IDAInit(mem_.get(), residual, t, yy_.get(), yp_.get()), "IDAInit", t);
    check(IDASetUserData(mem_.get(), this), "IDASetUserData", t);
    atol_.reset(N_VNew_Serial(n_, ctx_));
    ss::check_created(atol_.get(), "N_VNew_Serial");
    const double atol = options_.atol > 0 ? options_.atol : options_.rtol;
    const auto& nominal = problem_.nominals();
    for (int i = 0; i < n_; ++i) data(atol_)[i] = atol * nominal[i];
    check(IDASVtolerances(mem_.get(), options_.rtol, atol_.get()), "IDASVtolerances", t);
    id_.reset(N_VNew_Serial(n_, ctx_));
    ss::check_created(id_.get(), "N_VNew_Serial");
    for (int i = 0; i < n_; ++i) data(id_)[i] = i < nx_ ? 1.0 : 0.0;
    check(IDASetId(mem_.get(), id_.get()), "IDASetId", t);
    if (const int nr = problem_.num_roots(); nr > 0) {
      check(IDARootInit(mem_.get(), nr, root_functions), "IDARootInit", t);
      std::vector<int> directions = start_roots(nr, problem_.root_directions());
      check(IDASetRootDirection(mem_.get(), directions.data()), "IDASetRootDirection", t);
      check(IDASetNoInactiveRootWarn(mem_.get()), "IDASetNoInactiveRootWarn", t);
    }
    check(IDASetMaxNumSteps(mem_.get(), options_.max_steps), "IDASetMaxNumSteps", t);
    if (options_.max_step > 0) check(IDASetMaxStep(mem_.get(), options_.max_step), "IDASetMaxStep", t);
    matrix_.reset(SUNDenseMatrix(n_, n_, ctx_));
    ss::check_created(matrix_.get(), "SUNDenseMatrix");
    linear_.reset(SUNLinSol_Dense(yy_.get(), matrix_.get(), ctx_));
    ss::check_created(linear_.get(), "SUNLinSol_Dense");
    check(IDASetLinearSolver(mem_.get(), linear_.get(), matrix_.get()), "IDASetLinearSolver", t);
  }

  SolverStats current() const {
    SolverStats s;
    if (!mem_) return s;
    long v = 0;
    IDAGetNumSteps(mem_.get(), &v), s.steps = v;
    IDAGetNumResEvals(mem_.get(), &v), s.rhs_evals = v;
    IDAGetNumErrTestFails(mem_.get(), &v), s.error_test_failures = v;
    IDAGetNumNonlinSolvConvFails(mem_.get(), &v), s.nonlinear_failures = v;
    IDAGetNumJacEvals(mem_.get(), &v), s.jac_evals = v;
    long fe_ls = 0;  // difference-quotient Jacobian residuals count as residual work
    IDAGetNumLinResEvals(mem_.get(), &fe_ls);
    s.rhs_evals += fe_ls;
    if (!roots_found_.empty()) IDAGetNumGEvals(mem_.get(), &v), s.root_evals = v;
    return s;
  }

  // IDAReInit zeroes IDA's counters; keep the totals.
  void accumulate() { carried_ += current(); }

  // The component of y that explains the failure best, by weighted residual of the
  // loop equations at IDA's last iterate (a loop without a solution keeps a large
  // one) and, after steps, by weighted local error. -1 when nothing stands out.
  int culprit(bool after_steps, double t, bool algebraic_only) {
    if (IDAGetErrWeights(mem_.get(), scratch_.get()) < 0) return -1;
    const double* w = data(scratch_);
    std::vector<double> score(n_, 0.0);
    N_Vector ycur = nullptr, ypcur = nullptr;
    const double* y = data(yy_);
    const double* yp = data(yp_);
    // IDACalcIC's iterate is internal: there the start values stand in for it.
    if (after_steps && IDAGetCurrentY(mem_.get(), &ycur) >= 0 && IDAGetCurrentYp(mem_.get(), &ypcur) >= 0 &&
        ycur && ypcur)
      y = N_VGetArrayPointer(ycur), yp = N_VGetArrayPointer(ypcur);
    std::vector<double> y_copy(y, y + n_), yp_copy(yp, yp + n_);
    if (problem_.residual(std::min(t, t_left_), y_copy.data(), yp_copy.data(), data(scratch2_)) == 0)
      for (int i = nx_; i < n_; ++i) score[i] = std::abs(data(scratch2_)[i] * w[i]);
    if (after_steps && IDAGetEstLocalErrors(mem_.get(), scratch2_.get()) >= 0)
      for (int i = 0; i < n_; ++i) score[i] = std::max(score[i], std::abs(data(scratch2_)[i] * w[i]));
    int worst = -1;
    double worst_value = 0;
    for (int i = algebraic_only ? nx_ : 0; i < n_; ++i)
      if (std::isfinite(score[i]) && score[i] > worst_value) worst = i, worst_value = score[i];
    return worst;
  }

  [[noreturn]] void fail(int flag, const char* call, double t_reached, bool after_steps) {
    double t = t_reached;
    if (after_steps) IDAGetCurrentTime(mem_.get(), &t);
    std::ostringstream detail;
    std::string message = last_message_;
    while (!message.empty() && (message.back() == '.' || message.back() == ' ')) message.pop_back();
    detail << message;
    auto sep = [&]() -> std::ostringstream& {
      if (detail.tellp() > 0) detail << "; ";
      return detail;
    };
    int worst = culprit(after_steps, t, false);
    if (worst >= 0 && worst < nx_)
      sep() << "largest weighted local error in state '" << problem_.names()[worst] << "'";
    if (nz_ > 0) {
      // Name the loop: the one of the worst unknown, else that of the first.
      int k = worst >= nx_ ? worst : culprit(after_steps, t, true);
      if (k < 0) k = nx_;
      sep() << problem_.describe_algebraic(k - nx_) << " has no converging solution at t = " << t
            << " (worst unknown '" << problem_.names()[k]
            << "'); the loop may be singular there, or have no solution";
    }
    ss::check(flag, call, t, IDAGetReturnFlagName, detail.str());
    throw SolverError(t, std::string(call) + " failed");  // unreachable: check throws for flag < 0
  }

  SolverOptions options_;
  DaeProblem& problem_;
  int nx_, nz_, n_;
  double t_ = 0;
  double t_left_ = std::numeric_limits<double>::infinity();
  bool need_ic_ = true;
  sundials::Context ctx_;
  ss::Vector yy_, yp_, scratch_, scratch2_, atol_, id_;
  ss::Matrix matrix_;
  ss::LinearSolver linear_;
  std::unique_ptr<void, IdaDeleter> mem_;  // declared last: freed first
  SolverStats carried_;
  std::string last_message_;
};

// An ODE as a DAE without algebraic unknowns: F = f(t, x) - x'.
class OdeAsDae : public DaeProblem {
 public:
  explicit OdeAsDae(OdeProblem& ode) : ode_(ode) {}
  int num_differential() const override { return ode_.size(); }
  int num_algebraic() const override { return 0; }
  int residual(double t, const double* y, const double* yp, double* f) override {
    int flag = ode_.rhs(t, y, f);
    for (int i = 0, n = ode_.size(); i < n; ++i) f[i] -= yp[i];
    return flag;
  }
  void algebraic(double*) override {}
  void accept(double, const double*) override {}
  const std::vector<double>& nominals() const override { return ode_.nominals(); }
  const std::vector<std::string>& names() const override { return ode_.state_names(); }
  std::string describe_algebraic(int) const override { return ""; }
  int num_roots() const override { return ode_.num_roots(); }
  int roots(double t, const double* y, double* g) override { return ode_.roots(t, y, g); }
  const std::vector<int>& root_directions() const override { return ode_.root_directions(); }

 private:
  OdeProblem& ode_;
};

// Owns the adapter it integrates.
class OdeIdaSolver : public Solver {
 public:
  OdeIdaSolver(const SolverOptions& o, OdeProblem& ode) : dae_(ode), ida_(o, dae_) {}
  void reset(double t, const double* x) override { ida_.reset(t, x); }
  void advance(double t_out, double t_stop, double* x) override { ida_.advance(t_out, t_stop, x); }
  bool locates_roots() const override { return ida_.locates_roots(); }
  bool at_root() const override { return ida_.at_root(); }
  double root_time() const override { return ida_.root_time(); }
  const std::vector<int>& roots_found() const override { return ida_.roots_found(); }
  SolverStats stats() const override { return ida_.stats(); }
  std::string name() const override { return ida_.name(); }
  std::string linear_solver() const override { return ida_.linear_solver(); }
  std::string jacobian() const override { return ida_.jacobian(); }

 private:
  OdeAsDae dae_;
  IdaSolver ida_;
};

std::unique_ptr<Solver> ida_for_dae(const SolverOptions& options, DaeProblem& problem) {
  return std::make_unique<IdaSolver>(options, problem);
}

std::unique_ptr<Solver> ida_for_ode(const SolverOptions& options, OdeProblem& problem) {
  return std::make_unique<OdeIdaSolver>(options, problem);
}

constexpr IdaModule kIdaModule{ida_for_dae, ida_for_ode};

}  // namespace
}  // namespace blocksim

BLOCKSIM_DEFINE_MODULE(ida, blocksim::kIdaModule)
