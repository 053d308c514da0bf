// The module "nlopt": the tuner's search (tuner.h) with NLopt's algorithms.
#include "framework/studies/tuner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <nlopt.hpp>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/module_entry.h"

namespace blocksim {
namespace {

nlopt::algorithm local_algorithm(const std::string& name, size_t n) {
  // BOBYQA's quadratic model needs at least two variables; Sbplx does the same job in one.
  if (name == "bobyqa") return n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  throw InputError("unknown local algorithm '" + name + "' (bobyqa, sbplx, neldermead, cobyla)");
}

nlopt::algorithm global_algorithm(const std::string& name) {
  if (name == "direct") return nlopt::GN_DIRECT_L;
  if (name == "crs2") return nlopt::GN_CRS2_LM;
  throw InputError("unknown global algorithm '" + name + "' (direct, crs2, or none)");
}

std::string describe(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "objective below the stop value";
    case nlopt::FTOL_REACHED: return "objective change below ftol";
    case nlopt::XTOL_REACHED: return "step below xtol";
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::MAXTIME_REACHED: return "time limit";
    default: return "stopped (" + std::to_string(static_cast<int>(r)) + ")";
  }
}

class Search {
 public:
  Search(const std::vector<TunedParameter>& p, const TunerObjective& f, const TunerOptions& o)
      : params_(p), objective_(f), options_(o) {}

  std::vector<double> to_x(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (size_t i = 0; i < u.size(); ++i)
      x[i] = std::clamp(params_[i].lower + u[i] * (params_[i].upper - params_[i].lower), params_[i].lower,
                        params_[i].upper);
    return x;
  }
  std::vector<double> to_u(const std::vector<double>& x) const {
    std::vector<double> u(x.size());
    for (size_t i = 0; i < x.size(); ++i) u[i] = (x[i] - params_[i].lower) / (params_[i].upper - params_[i].lower);
    return u;
  }

  // The value NLopt sees. An exception from the objective (bad input, not a failed
  // run) is kept and NLopt is stopped; minimize() rethrows it.
  double evaluate(const std::vector<double>& u) {
    if (!start_u_.empty() && u == start_u_) return start_seen_;  // NLopt evaluates its start again
    std::vector<double> x = to_x(u);
    std::pair<double, bool> r;
    try {
      r = objective_(x);
    } catch (const Interrupted& e) {  // the point is not evaluated; the search ends with what it has
      result_.interrupted = e.signal();
      throw nlopt::forced_stop();
    } catch (...) {
      pending_ = std::current_exception();
      throw nlopt::forced_stop();
    }
    auto [value, feasible] = r;
    feasible = feasible && std::isfinite(value);
    TuneResult& res = result_;
    ++res.evaluations;
    double seen = value;
    if (feasible) {
      worst_feasible_ = std::max(worst_feasible_, value);
      if (!res.feasible || value < res.best_value) {
        res.best = x;
        res.best_value = value;
        res.feasible = true;
      }
    } else {
      ++res.infeasible;
      seen = std::isfinite(worst_feasible_) ? 10 * std::abs(worst_feasible_) + 1e-300 : 1e6;
    }
    if (res.evaluations == 1) {
      res.start = x;
      res.start_value = value;
      res.start_feasible = feasible;
      if (!feasible) {
        res.best = x;
        res.best_value = value;
      }
      start_u_ = u;
      start_seen_ = seen;
    }
    if (options_.progress) {
      TunerProgress p;
      p.evaluation = res.evaluations;
      p.max_evals = options_.max_evals;
      p.stage = stage_;
      p.x = x;
      p.value = value;
      p.feasible = feasible;
      p.best_x = res.best;
      p.best_value = res.best_value;
      p.best_feasible = res.feasible;
      options_.progress(p);
    }
    return seen;
  }

  // One NLopt stage from u (NLopt leaves its best point there); returns why it stopped.
  std::string stage(nlopt::algorithm a, const std::string& label, std::vector<double>& u, int evals, bool global) {
    stage_ = label;
    size_t n = u.size();
    nlopt::opt opt(a, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(std::max(1, evals));
    opt.set_xtol_abs(options_.xtol);
    opt.set_ftol_rel(options_.ftol_rel);
    if (!global) opt.set_initial_step(std::vector<double>(n, 0.1));
    opt.set_min_objective(
        [](unsigned dim, const double* x, double*, void* self) {
          return static_cast<Search*>(self)->evaluate(std::vector<double>(x, x + dim));
        },
        this);
    double f = 0;
    try {
      return describe(opt.optimize(u, f));
    } catch (const nlopt::roundoff_limited&) {
      return "limited by round-off";
    } catch (const nlopt::forced_stop&) {
      if (pending_) std::rethrow_exception(pending_);
      return result_.interrupted ? "interrupted" : "stopped";
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("NLopt rejected the problem: ") + e.what());
    } catch (const std::runtime_error& e) {
      if (pending_) std::rethrow_exception(pending_);
      return std::string("NLopt failure: ") + e.what();
    }
  }

  // The start point, evaluated outside NLopt.
  void start(const std::vector<double>& u) {
    try {
      evaluate(u);
    } catch (const nlopt::forced_stop&) {
      if (pending_) std::rethrow_exception(pending_);  // else interrupted: nothing evaluated
    }
  }

  TuneResult& result() { return result_; }

 private:
  const std::vector<TunedParameter>& params_;
  const TunerObjective& objective_;
  const TunerOptions& options_;
  TuneResult result_;
  std::string stage_ = "start";
  double worst_feasible_ = -std::numeric_limits<double>::infinity();
  std::vector<double> start_u_;
  double start_seen_ = 0;
  std::exception_ptr pending_;
};


TuneResult minimize_with_nlopt(const std::vector<TunedParameter>& params, const TunerObjective& objective,
                               const TunerOptions& o) {
  if (params.empty()) throw InputError("nothing to tune: give at least one parameter to vary");
  for (const auto& p : params) {
    if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower < p.upper))
      throw InputError("parameter '" + p.name + "': the bounds must be finite with LO < HI");
    if (!(p.start >= p.lower && p.start <= p.upper))
      throw InputError("parameter '" + p.name + "': the start value is outside [LO, HI]");
  }
  if (o.max_evals < 2) throw InputError("the evaluation budget must be at least 2");
  nlopt::algorithm local = local_algorithm(o.local, params.size());
  std::optional<nlopt::algorithm> global;
  if (!o.global.empty() && o.global != "none") global = global_algorithm(o.global);

  Search s(params, objective, o);
  std::vector<double> x0;
  for (const auto& p : params) x0.push_back(p.start);
  std::vector<double> u0 = s.to_u(x0);
  s.start(u0);
  TuneResult& r = s.result();
  int left = o.max_evals - 1;
  if (r.interrupted) {
    r.stop_reason = "interrupted";
    return s.result();
  }
  if (global) {
    nlopt::srand(o.seed);
    int g = o.global_evals > 0 ? std::min(o.global_evals, left - 1) : left / 2;
    std::vector<double> gu = u0;
    r.stop_reason = "global: " + s.stage(*global, "global " + o.global, gu, g, true);
    left = o.max_evals - r.evaluations;
  }
  if (r.interrupted) return s.result();
  if (left > 0) {
    // From the best point so far; NLopt's first call there is answered from the start's value.
    std::vector<double> u = r.feasible ? s.to_u(r.best) : u0;
    std::string why = s.stage(local, "local " + o.local, u, left + (u == u0 ? 1 : 0), false);
    r.stop_reason += (r.stop_reason.empty() ? "" : "; ") + std::string("local: ") + why;
  } else if (r.stop_reason.empty()) {
    r.stop_reason = "evaluation budget used";
  }
  return s.result();
}

constexpr TunerModule kNloptModule{minimize_with_nlopt};

}  // namespace
}  // namespace blocksim

BLOCKSIM_DEFINE_MODULE(nlopt, blocksim::kNloptModule)
