#include "tools/bench/baseline_actuator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.hpp>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace blocksim::bench {
namespace {

// ---------------------------------------------------------------------------------
// Physics (MODEL.md 1.1-1.6). Constants that need pow/sqrt are computed once.

// MODEL.md 1.1: C1, C2, Pcr from k and R, never typed in.
struct Orifice {
  explicit Orifice(const ActuatorParams& p)
      : inv_k(1.0 / p.k),
        km1_over_k((p.k - 1.0) / p.k),
        pcr(std::pow(2.0 / (p.k + 1.0), p.k / (p.k - 1.0))),
        r_lam(p.r_lam),
        choked(p.Cf * std::sqrt(p.k / p.R * std::pow(2.0 / (p.k + 1.0), (p.k + 1.0) / (p.k - 1.0))) /
               std::sqrt(p.T)),
        subsonic(p.Cf * std::sqrt(p.k / p.R * 2.0 / (p.k - 1.0)) / std::sqrt(p.T)),
        sub_at_lam(subsonic_shape(p.r_lam) / (1.0 - p.r_lam)) {}

  // r^(1/k) sqrt(1 - r^((k-1)/k)), the subsonic pressure-ratio factor.
  double subsonic_shape(double r) const {
    return std::pow(r, inv_k) * std::sqrt(1.0 - std::pow(r, km1_over_k));
  }

  // Flow for Pu >= Pd, >= 0.
  double forward(double pu, double pd, double av) const {
    if (pu <= 0.0) return 0.0;  // only reachable in a Newton iterate; no gas to move
    const double r = pd / pu;
    if (r <= pcr) return choked * av * pu;
    // Laminar band: linear in (1 - r) so the slope stays finite at Pd = Pu.
    if (r > r_lam) return subsonic * av * pu * sub_at_lam * (1.0 - r);
    return subsonic * av * pu * subsonic_shape(r);
  }

  // Signed: from the higher to the lower pressure.
  double flow(double p1, double p2, double av) const {
    if (av <= 0.0) return 0.0;
    return p1 >= p2 ? forward(p1, p2, av) : -forward(p2, p1, av);
  }

  double inv_k, km1_over_k, pcr, r_lam;
  double choked;      // Cf C1 / sqrt(T)
  double subsonic;    // Cf C2 / sqrt(T)
  double sub_at_lam;  // subsonic_shape(r_lam) / (1 - r_lam)
};

// State indices. Controller states exist only in closed loop.
enum : int { kX, kV, kPA, kPB, kZ, kI, kF };

class Actuator {
 public:
  struct Outputs {
    double u, mA, mB, Ff;
  };

  explicit Actuator(const BaselineConfig& c)
      : c_(c),
        p_(c.plant),
        orifice_(c.plant),
        aa_(std::numbers::pi * p_.d * p_.d / 4.0),
        ar_(std::numbers::pi * p_.drod * p_.drod / 4.0),
        ab_(aa_ - ar_),  // MODEL.md 1.3 / section 4 item 3: rod side uses AA - Ar
        inv_mass_(1.0 / (c.ML + p_.Mp)),
        krt_(p_.k * p_.R * p_.T) {}

  int num_states() const { return c_.mode == BaselineMode::kOpenLoop ? 5 : 7; }
  double area_a() const { return aa_; }

  // Evaluates the whole actuator at (t, y); writes dy/dt when dydt != nullptr.
  Outputs evaluate(double t, const double* y, double* dydt) const {
    const double x = y[kX], v = y[kV], pa = y[kPA], pb = y[kPB], z = y[kZ];

    // Control voltage, MODEL.md 1.6, saturated before the valve (1.2).
    double u = 0.0;
    if (c_.mode == BaselineMode::kOpenLoop) {
      u = std::clamp(c_.u_open(t), -p_.umax, p_.umax);
    } else {
      const BaselineGains& g = c_.gains;
      const double e = c_.x_ref(t) - x;
      const double d = g.N * (g.Kd * e - y[kF]);  // filtered derivative, dF/dt = d
      const double u_pre = g.Kp * e + y[kI] + d;
      const double u_sat = std::clamp(u_pre, -p_.umax, p_.umax);
      if (dydt != nullptr) {
        dydt[kI] = g.Ki * e + g.Kb * (u_sat - u_pre);  // back-calculation anti-windup
        dydt[kF] = d;
      }
      u = c_.mode == BaselineMode::kClosedLoopPid
              ? u_sat
              : std::clamp(u_sat + g.Kv * (c_.dx_ref(t) - v), -p_.umax, p_.umax);
    }

    // Valve, MODEL.md 1.2: zero-lapped 4-way, one opening area on both open paths.
    const double av = valve_area_(u);
    double m_a = 0.0, m_b = 0.0;
    if (u > 0.0) {  // supply -> A, B -> exhaust
      m_a = orifice_.flow(p_.Ps, pa, av);
      m_b = -orifice_.flow(pb, p_.Pa, av);
    } else if (u < 0.0) {  // supply -> B, A -> exhaust
      m_a = -orifice_.flow(pa, p_.Pa, av);
      m_b = orifice_.flow(p_.Ps, pb, av);
    }

    // LuGre, MODEL.md 1.5.
    const double g_v = p_.Fc + (p_.Fs - p_.Fc) * std::exp(-(v / p_.vs) * (v / p_.vs));
    const double dz = v - p_.sigma0 * std::abs(v) * z / g_v;
    const double ff = p_.sigma0 * z + p_.sigma1 * dz + p_.B * v;

    if (dydt != nullptr) {
      // Chambers, MODEL.md 1.3.
      const double va = aa_ * x + p_.V0A;
      const double vb = ab_ * (p_.L - x) + p_.V0B;
      dydt[kPA] = krt_ / va * m_a - p_.k * pa / va * aa_ * v;
      dydt[kPB] = krt_ / vb * m_b + p_.k * pb / vb * ab_ * v;

      // End stops, MODEL.md 1.4: one-sided, push only while penetrating.
      double f_stop = 0.0;
      if (x < 0.0) {
        f_stop = std::max(0.0, p_.kstop * (0.0 - x) - p_.cstop * v);
      } else if (x > p_.L) {
        f_stop = -std::max(0.0, p_.kstop * (x - p_.L) + p_.cstop * v);
      }
      // Piston, MODEL.md 1.4 (absolute pressures; ambient acts on the rod end).
      dydt[kX] = v;
      dydt[kV] = (pa * aa_ - pb * ab_ - p_.Pa * ar_ - ff - p_.FL + f_stop) * inv_mass_;
      dydt[kZ] = dz;
    }
    return {u, m_a, m_b, ff};
  }

 private:
  double valve_area_(double u) const {
    const double spool = p_.Cv * std::abs(u);
    return spool * spool * std::numbers::pi / 4.0;
  }

  const BaselineConfig& c_;
  const ActuatorParams& p_;
  Orifice orifice_;
  double aa_, ar_, ab_, inv_mass_, krt_;
};

// ---------------------------------------------------------------------------------
// SUNDIALS plumbing: RAII owners and one return-code check.

struct CvodeFree {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
struct VectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
using CvodeMem = std::unique_ptr<void, CvodeFree>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinSol = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolFree>;

// What the C callbacks share with run_baseline.
struct CallbackData {
  const Actuator* model = nullptr;
  double seg_lo = 0.0;    // current integration segment [seg_lo, seg_hi]
  double seg_hi_in = 0.0; // last time that still belongs to it (just below a breakpoint)
  long rhs_calls = 0;
  std::exception_ptr error;  // an exception from user code, rethrown after CVODE returns
  std::string last_message;  // CVODE's own error text, for the exception
  std::string rhs_problem;   // why the right-hand side last refused a point
};

enum class FlagKind { kCvode, kLinearSolver };

// Every SUNDIALS return code goes through here; negative is failure.
void check(int flag, const char* call, const CallbackData& data,
           FlagKind kind = FlagKind::kCvode, double t = std::numeric_limits<double>::quiet_NaN()) {
  if (flag >= 0) return;
  if (data.error) std::rethrow_exception(data.error);
  char* name = kind == FlagKind::kCvode ? CVodeGetReturnFlagName(flag)
                                         : CVodeGetLinReturnFlagName(flag);
  std::ostringstream msg;
  msg << "baseline: " << call << " failed with " << (name != nullptr ? name : "unknown flag")
      << " (" << flag << ")";
  std::free(name);  // SUNDIALS allocates the name with malloc
  if (std::isfinite(t)) msg << " at t = " << t << " s";
  if (!data.last_message.empty()) msg << ": " << data.last_message;
  if (!data.rhs_problem.empty()) msg << " (last right-hand side failure: " << data.rhs_problem << ")";
  throw std::runtime_error(msg.str());
}

template <typename T>
T check_created(T ptr, const char* call) {
  if (ptr == nullptr) throw std::runtime_error(std::string("baseline: ") + call + " returned NULL");
  return ptr;
}

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  ++data->rhs_calls;
  try {
    // Inputs as the current segment sees them: at (or a rounding error past) its end
    // the left value, never the value after the edge.
    const double te = std::clamp(static_cast<double>(t), data->seg_lo, data->seg_hi_in);
    const double* yv = N_VGetArrayPointer(y);
    double* dy = N_VGetArrayPointer(ydot);
    // A NaN voltage would otherwise read as "valve closed" (neither > 0 nor < 0).
    const double u = data->model->evaluate(te, yv, dy).u;
    bool finite = std::isfinite(u);
    for (sunindextype i = 0; i < N_VGetLength(ydot); ++i) finite = finite && std::isfinite(dy[i]);
    if (!finite) {
      std::ostringstream why;
      why << "non-finite " << (std::isfinite(u) ? "derivative" : "control voltage u") << " at t = "
          << te << " s";
      data->rhs_problem = why.str();
      return 1;  // recoverable: CVODE retries with a smaller step, then gives up
    }
    return 0;
  } catch (...) {
    data->error = std::current_exception();
    return -1;
  }
}

void error_handler(int /*code*/, const char* module, const char* function, char* msg,
                   void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  data->last_message = std::string(module) + "::" + function + ": " + msg;
}

void validate(const BaselineConfig& c) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("baseline: " + what);
  };
  require(c.ML > 0.0 && std::isfinite(c.ML), "ML must be > 0");
  require(c.t_end > 0.0 && std::isfinite(c.t_end), "t_end must be > 0");
  require(c.output_interval > 0.0 && c.output_interval <= c.t_end,
          "output_interval must be in (0, t_end]");
  require(c.rtol > 0.0 && c.rtol < 1.0, "rtol must be in (0, 1)");
  if (c.mode == BaselineMode::kOpenLoop) {
    require(static_cast<bool>(c.u_open), "open loop needs u_open");
  } else {
    require(static_cast<bool>(c.x_ref), "closed loop needs x_ref");
    require(c.mode != BaselineMode::kClosedLoopCascade || static_cast<bool>(c.dx_ref),
            "cascade needs dx_ref");
  }
  const ActuatorParams& p = c.plant;
  require(p.k > 1.0 && p.R > 0.0 && p.T > 0.0 && p.Pa > 0.0 && p.Ps > p.Pa, "gas parameters");
  require(p.r_lam > 0.0 && p.r_lam < 1.0, "r_lam must be in (0, 1)");
  require(p.d > p.drod && p.drod >= 0.0 && p.L > 0.0 && p.V0A > 0.0 && p.V0B > 0.0,
          "cylinder geometry (need d > drod >= 0, L > 0, V0A, V0B > 0)");
  require(p.Fc > 0.0 && p.Fs >= p.Fc && p.vs > 0.0, "friction (need Fs >= Fc > 0, vs > 0)");
}

// Output times 0, dt, 2 dt, ... (as k*dt, no drift), ending exactly at t_end.
std::vector<double> output_times(double t_end, double dt) {
  std::vector<double> ts;
  const auto n = static_cast<long>(std::floor(t_end / dt * (1.0 + 1e-12)));
  for (long k = 0; k <= n; ++k) ts.push_back(std::min(static_cast<double>(k) * dt, t_end));
  if (t_end - ts.back() > 1e-9 * dt) ts.push_back(t_end);
  return ts;
}

}  // namespace

double e1a_voltage(double t) {
  if (t < 0.1) return 0.0;
  return t < 2.0 ? 2.0 : -2.0;
}

BaselineConfig e1a_config(double ML) {
  BaselineConfig c;
  c.ML = ML;
  return c;
}

BaselineConfig step_config(BaselineMode mode, double ML) {
  BaselineConfig c;
  c.mode = mode;
  c.ML = ML;
  c.t_end = mode == BaselineMode::kClosedLoopPid ? 15.0 : 10.0;
  c.breakpoints.clear();  // the step is at t = 0, before the first step is taken
  return c;
}

double orifice_mass_flow(double P1, double P2, double Av, const ActuatorParams& p) {
  return Orifice(p).flow(P1, P2, Av);
}

double valve_area(double u, const ActuatorParams& p) {
  const double spool = p.Cv * std::abs(u);  // MODEL.md 1.2: X = Cv u
  return spool * spool * std::numbers::pi / 4.0;
}

BaselineResult run_baseline(const BaselineConfig& config) {
  validate(config);
  const auto wall_start = std::chrono::steady_clock::now();
  const Actuator model(config);
  const int n = model.num_states();

  std::vector<double> stops;  // breakpoints inside (0, t_end), sorted, then t_end
  for (double b : config.breakpoints) {
    if (b > 0.0 && b < config.t_end) stops.push_back(b);
  }
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
  stops.push_back(config.t_end);

  CallbackData data;
  data.model = &model;
  sundials::Context ctx;  // SUNDIALS 6: one per solver instance

  Vector y(check_created(N_VNew_Serial(n, ctx), "N_VNew_Serial"));
  Vector atol(check_created(N_VNew_Serial(n, ctx), "N_VNew_Serial"));
  double* yv = N_VGetArrayPointer(y.get());
  const InitialState& s0 = config.initial;
  yv[kX] = s0.x;
  yv[kV] = s0.v;
  yv[kPA] = s0.PA;
  yv[kPB] = s0.PB;
  yv[kZ] = s0.z;
  if (n == 7) {
    // MODEL.md 1.6: I(0) = 0; F(0) = Kd e(0) so that D(0) = 0 (no derivative kick).
    yv[kI] = 0.0;
    yv[kF] = config.gains.Kd * (config.x_ref(0.0) - s0.x);
  }
  // Per-state absolute tolerance = rtol * nominal magnitude. The nominals are the
  // ones the blocks declare (Piston, Chamber, LuGreFriction, PID), so that a diagram
  // and this baseline solve the same problem to the same tolerances: the PID's
  // filter state F follows Kd*e with errors of order 0.1 m, hence 0.1*Kd (floored).
  const std::array<double, 7> nominal{
      0.1, 0.1, 1e5, 1e5, 1e-5, 1.0, std::max(std::abs(config.gains.Kd) * 0.1, 1e-3)};
  double* av = N_VGetArrayPointer(atol.get());
  for (int i = 0; i < n; ++i) av[i] = config.rtol * nominal[static_cast<std::size_t>(i)];

  // Declared before the CVODE memory so they are destroyed after it: CVodeFree
  // releases its interface to them, and must run while they still exist.
  Matrix jac(check_created(SUNDenseMatrix(n, n, ctx), "SUNDenseMatrix"));
  LinSol solver(check_created(SUNLinSol_Dense(y.get(), jac.get(), ctx), "SUNLinSol_Dense"));

  // Fixed SUNDIALS set-up order: create, init, tolerances, user data, linear solver.
  CvodeMem mem(check_created(CVodeCreate(CV_BDF, ctx), "CVodeCreate"));
  check(CVodeSetErrHandlerFn(mem.get(), error_handler, &data), "CVodeSetErrHandlerFn", data);
  check(CVodeInit(mem.get(), rhs, 0.0, y.get()), "CVodeInit", data);
  check(CVodeSVtolerances(mem.get(), config.rtol, atol.get()), "CVodeSVtolerances", data);
  check(CVodeSetUserData(mem.get(), &data), "CVodeSetUserData", data);
  check(CVodeSetLinearSolver(mem.get(), solver.get(), jac.get()), "CVodeSetLinearSolver", data,
        FlagKind::kLinearSolver);
  // No CVodeSetJacFn: CVODE's difference-quotient dense Jacobian.
  // Each CVode call covers one output interval; this bounds a stuck solver, not us.
  check(CVodeSetMaxNumSteps(mem.get(), 50000), "CVodeSetMaxNumSteps", data);

  BaselineResult result;
  // Counters restart with every CVodeReInit, so they are summed per segment.
  const auto add_counters = [&] {
    long nst = 0, netf = 0, ncfn = 0, nje = 0;
    check(CVodeGetNumSteps(mem.get(), &nst), "CVodeGetNumSteps", data);
    check(CVodeGetNumErrTestFails(mem.get(), &netf), "CVodeGetNumErrTestFails", data);
    check(CVodeGetNumNonlinSolvConvFails(mem.get(), &ncfn), "CVodeGetNumNonlinSolvConvFails",
          data);
    check(CVodeGetNumJacEvals(mem.get(), &nje), "CVodeGetNumJacEvals", data,
          FlagKind::kLinearSolver);
    result.steps += nst;
    result.error_test_fails += netf;
    result.nonlinear_fails += ncfn;
    result.jac_evals += nje;
  };

  std::size_t seg = 0;
  const auto enter_segment = [&](double t0) {
    data.seg_lo = t0;
    data.seg_hi_in = seg + 1 < stops.size() ? std::nextafter(stops[seg], t0) : stops[seg];
    check(CVodeSetStopTime(mem.get(), stops[seg]), "CVodeSetStopTime", data, FlagKind::kCvode,
          t0);
  };
  enter_segment(0.0);

  const std::vector<double> times = output_times(config.t_end, config.output_interval);
  for (auto* v : {&result.t, &result.x, &result.v, &result.PA, &result.PB, &result.z, &result.u,
                  &result.mA, &result.mB, &result.Ff}) {
    v->reserve(times.size());
  }
  const auto record = [&](double t) {
    const Actuator::Outputs o = model.evaluate(t, yv, nullptr);
    result.t.push_back(t);
    result.x.push_back(yv[kX]);
    result.v.push_back(yv[kV]);
    result.PA.push_back(yv[kPA]);
    result.PB.push_back(yv[kPB]);
    result.z.push_back(yv[kZ]);
    result.u.push_back(o.u);
    result.mA.push_back(o.mA);
    result.mB.push_back(o.mB);
    result.Ff.push_back(o.Ff);
  };
  record(0.0);

  // An output within this distance of a breakpoint is taken at the breakpoint.
  const double snap = 1e-9 * config.output_interval;
  for (std::size_t k = 1; k < times.size(); ++k) {
    double tout = times[k];
    for (;;) {
      const double edge = stops[seg];
      const bool at_edge = std::abs(tout - edge) <= snap;
      if (at_edge) tout = edge;
      // Interpolated output (CV_NORMAL): CVODE steps past tout, never past the edge.
      const double target = at_edge || tout < edge ? tout : edge;
      sunrealtype tret = 0.0;
      const int flag = CVode(mem.get(), target, y.get(), &tret, CV_NORMAL);
      if (flag < 0) {
        // Report where it failed, not where it was heading; if even that query
        // fails, the target time is the best we have (the original error matters).
        sunrealtype t_now = target;
        if (CVodeGetCurrentTime(mem.get(), &t_now) != CV_SUCCESS) t_now = target;
        check(flag, "CVode", data, FlagKind::kCvode, t_now);
      }
      if (target == edge && seg + 1 < stops.size()) {
        // Restart at the discontinuity: fresh order-1 history, no stale step size.
        add_counters();
        ++seg;
        check(CVodeReInit(mem.get(), edge, y.get()), "CVodeReInit", data, FlagKind::kCvode, edge);
        enter_segment(edge);
      }
      if (target == tout) break;
    }
    record(tout);
  }
  add_counters();
  result.rhs_evals = data.rhs_calls;
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace blocksim::bench
