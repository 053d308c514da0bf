#include "framework/simulation/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "framework/jacobian/analytic_jacobian.h"
#include "framework/simulation/model_ode.h"
#include "framework/simulation/state_values.h"
#include "framework/error.h"
#include "framework/simulation/model_dae.h"
#include "framework/simulation/progress.h"
#include "framework/simulation/validate.h"

namespace blocksim {
namespace {

// The sample hits of every discrete rate, in time order: hit k of a rate is at
// offset + k*period, computed by multiplication so that hits of rates that coincide
// (1 ms and 2 ms) land on the same double, or within eps of it.
class SampleClock {
 public:
  SampleClock(const std::vector<SampleRate>& rates, double t0, double eps) : rates_(rates), k_(rates.size()) {
    for (size_t r = 0; r < rates.size(); ++r)
      k_[r] = static_cast<long>(std::ceil((t0 - eps - rates[r].offset) / rates[r].period));
  }
  double next() const {
    double t = std::numeric_limits<double>::infinity();
    for (size_t r = 0; r < rates_.size(); ++r) t = std::min(t, at(r));
    return t;
  }
  // Flags the rates with a hit at t and moves them to their next hit; true if any.
  bool take(double t, double eps, std::vector<char>& hit) {
    hit.assign(rates_.size(), 0);
    bool any = false;
    for (size_t r = 0; r < rates_.size(); ++r)
      if (std::abs(at(r) - t) <= eps) hit[r] = 1, ++k_[r], any = true;
    return any;
  }

 private:
  double at(size_t r) const { return rates_[r].offset + static_cast<double>(k_[r]) * rates_[r].period; }
  const std::vector<SampleRate>& rates_;
  std::vector<long> k_;
};

// A diagram without states needs no integration.
class AlgebraicOnly : public Solver {
 public:
  void reset(double, const double*) override {}
  void advance(double, double, double*) override {}
  SolverStats stats() const override { return {}; }
  std::string name() const override { return "none (no states)"; }
};

std::string non_finite_message(const NonFinite& nf) {
  std::ostringstream s;
  s << "non-finite " << nf.what << " = " << nf.value << " at t = " << nf.time;
  return s.str();
}

}  // namespace

std::vector<double> SimulationResult::column(const std::string& name) const {
  auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("no column '" + name + "'");
  size_t c = static_cast<size_t>(it - columns.begin());
  std::vector<double> v(rows());
  for (size_t r = 0; r < v.size(); ++r) v[r] = values[r * columns.size() + c];
  return v;
}

std::vector<double> output_times(const SimulationOptions& o) {
  validate(o);  // the last line of defence: every setting in range, whoever set it
  if (!(o.t_end > o.t0)) throw InputError("t_end must be greater than the start time");
  if (!o.output_times.empty()) {
    std::vector<double> t = o.output_times;
    std::sort(t.begin(), t.end());
    for (double ti : t)
      if (ti < o.t0 || ti > o.t_end) {
        std::ostringstream s;
        s << "output time " << ti << " is outside [" << o.t0 << ", " << o.t_end << "]";
        throw InputError(s.str());
      }
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
  }
  if (!(o.output_interval > 0)) throw InputError("output interval must be > 0");
  double n_real = (o.t_end - o.t0) / o.output_interval;
  if (n_real > 5e7) throw InputError("output interval gives more than 5e7 rows; use a larger one");
  auto n = static_cast<long>(std::floor(n_real + 1e-9));
  std::vector<double> t;
  t.reserve(n + 2);
  for (long k = 0; k <= n; ++k) t.push_back(o.t0 + static_cast<double>(k) * o.output_interval);
  if (o.t_end - t.back() > 1e-9 * o.output_interval) t.push_back(o.t_end);
  else t.back() = o.t_end;
  return t;
}

SimulationResult simulate(CompiledModel& model, const SimulationOptions& o) {
  const std::vector<double> times = output_times(o);
  SimulationResult r;
  r.columns.push_back("time");
  for (const auto& c : model.log_columns()) r.columns.push_back(c);
  const size_t width = r.columns.size();
  validate_result_size(times.size(), width);
  validate_sample_rates(model, o);
  r.values.reserve(times.size() * width);

  ModelOde problem(model);
  problem.enable_roots(o.zero_crossing);
  // A model with algebraic loops runs on IDA, as the DAE of its states and loop unknowns.
  ModelDae dae(model);
  dae.enable_roots(o.zero_crossing);
  SolverOptions solver_options = o.solver;
  solver_options.method = solver_method_for(model, o.solver);
  check_jacobian_kind(solver_options.jacobian);
  std::unique_ptr<Solver> solver = model.num_algebraic() > 0 ? make_ida_solver(solver_options, dae)
                                   : model.num_states() > 0  ? make_solver(solver_options, problem)
                                                             : std::make_unique<AlgebraicOnly>();
  r.solver = solver->name();
  r.linear_solver = solver->linear_solver();
  r.jacobian = solver->jacobian();
  // CVODE refuses an analytic Jacobian it cannot have; IDA never has one.
  if (solver_options.jacobian == "analytic" && r.jacobian == "fd") {
    std::string why = AnalyticJacobian::unavailable_reason(model);
    if (why.empty()) why = "solver " + r.solver + " uses its own finite differences";
    throw InputError("jacobian 'analytic' is not available: " + why + " (use 'auto' or 'fd')");
  }

  auto start = std::chrono::steady_clock::now();
  std::vector<double> x;
  auto record = [&](double t) {
    if (!model.compute_outputs(t, x.data())) throw SolverError(t, non_finite_message(*model.non_finite()));
    // Rows go straight into the result (its capacity was reserved above).
    const size_t at = r.values.size();
    r.values.resize(at + width);
    r.values[at] = t;
    model.read_logs(r.values.data() + at + 1);
  };

  // Segment ends: each discontinuity, each sample hit, each located crossing, t_end.
  const std::vector<double> discontinuities = model.discontinuities(o.t0, o.t_end);
  const double eps = 1e-12 * std::max(1.0, std::abs(o.t_end));
  SampleClock clock(model.sample_rates(), o.t0, eps);
  size_t next_discontinuity = 0;
  auto next_stop = [&]() {
    double s = std::min(o.t_end, clock.next());
    if (next_discontinuity < discontinuities.size()) s = std::min(s, discontinuities[next_discontinuity]);
    return s;
  };

  // Events: the solver locates crossings only when detection is on and it can.
  const int nz = model.num_zero_crossings();
  bool detect = o.zero_crossing && nz > 0;
  if (detect && !solver->locates_roots()) {
    detect = false;
    // Without states there is nothing to integrate, so nothing to locate: no warning.
    if (model.num_states() > 0)
      r.warnings.push_back("solver " + r.solver +
                           " does not locate zero crossings: modes follow their signals and no event is detected");
  }
  model.set_zero_crossing_detection(detect);
  std::vector<double> g_before(static_cast<size_t>(nz)), g_after(static_cast<size_t>(nz));
  std::vector<int> directions(static_cast<size_t>(nz));
  std::vector<char> hits;
  struct Chatter {
    double last = -std::numeric_limits<double>::infinity();
    int count = 0;
  };
  std::vector<Chatter> chatter(static_cast<size_t>(model.num_blocks()));
  bool warned_unsettled = false;
  const int max_sweeps = 50;

  auto settle = [&](double t_now) {
    if (!model.settle_instant(t_now, x.data(), max_sweeps) && !warned_unsettled) {
      std::ostringstream w;
      w << "modes did not settle within " << max_sweeps << " sweeps at t = " << t_now;
      r.warnings.push_back(w.str());
      warned_unsettled = true;
    }
  };
  // The crossings in `directions`: logged, counted for the chattering guard.
  auto log_crossings = [&](double t_now) {
    bool any = false;
    int last_block = -1;
    for (int i = 0; i < nz; ++i) {
      if (directions[static_cast<size_t>(i)] == 0) continue;
      any = true;
      const int b = model.zero_crossing_block(i);
      r.events.push_back({t_now, model.block_path(b), model.zero_crossing_name(i), directions[static_cast<size_t>(i)]});
      if (b == last_block) continue;  // one count per block and instant
      last_block = b;
      Chatter& c = chatter[static_cast<size_t>(b)];
      c.count = t_now - c.last <= o.chatter_interval ? c.count + 1 : 1;
      c.last = t_now;
      if (c.count >= o.max_consecutive_crossings) {
        model.suspend_zero_crossings(b);
        std::ostringstream w;
        w << "zero-crossing detection of '" << model.block_path(b) << "' suspended at t = " << t_now << " after "
          << c.count << " consecutive crossings, each within " << o.chatter_interval
          << " s of the previous one (chattering); its modes now follow its signals";
        r.warnings.push_back(w.str());
        c.count = 0;
      }
    }
    return any;
  };
  // A surface that is exactly zero at a restart: the solver takes the side it moves to
  // as its sign and never reports it leaving zero (CVODE probes a tiny step ahead), so
  // the mode must already be that side's (a valve starting closed at u = 0 with u about
  // to rise). The side: the surface a short step ahead along the derivatives, modes held.
  std::vector<double> g_probe(static_cast<size_t>(nz)), x_probe, dx_probe;
  auto resolve_zero_surfaces = [&](double t_now) {
    model.compute_zero_crossings(t_now, x.data(), g_after.data());
    if (std::none_of(g_after.begin(), g_after.end(), [](double g) { return g == 0; })) return;
    const double delta = std::min(1e-9 * std::max(1.0, std::abs(t_now)), 0.5 * (next_stop() - t_now));
    if (!(delta > 0) || model.num_states() == 0) return;
    const size_t n = static_cast<size_t>(model.num_states());
    dx_probe.resize(n);
    x_probe.resize(n);
    model.compute_derivatives(t_now, x.data(), dx_probe.data());
    for (size_t i = 0; i < n; ++i) x_probe[i] = x[i] + delta * dx_probe[i];
    model.compute_zero_crossings(t_now + delta, x_probe.data(), g_probe.data());
    model.clear_non_finite();
    for (size_t i = 0; i < g_after.size(); ++i)
      directions[i] = g_after[i] == 0 && g_probe[i] != 0 ? (g_probe[i] > 0 ? 1 : -1) : 0;
    model.set_crossings(directions);
    settle(t_now);  // also brings the signals back to (t_now, x)
  };

  // One event instant: see simulation.h. `root` when the solver stopped at a root.
  auto process_instant = [&](double t_now, bool root, bool first) {
    if (detect && !root && !first)
      model.compute_zero_crossings(std::nextafter(t_now, -std::numeric_limits<double>::infinity()), x.data(),
                                   g_before.data());
    const bool hit = clock.take(t_now, eps, hits);
    if (hit) {
      model.set_hits(hits);
      ++r.sample_hits;
    }
    if (root) {
      const std::vector<int>& found = solver->roots_found();
      for (int i = 0; i < nz; ++i) directions[static_cast<size_t>(i)] = found[static_cast<size_t>(i)];
      model.set_crossings(directions);
    }
    settle(t_now);
    if (detect && !root && !first) {
      model.compute_zero_crossings(t_now, x.data(), g_after.data());
      for (size_t i = 0; i < g_after.size(); ++i) {
        const double a = g_before[i], b = g_after[i];
        int d = a < 0 && b >= 0 ? 1 : a > 0 && b <= 0 ? -1 : 0;
        const int want = model.zero_crossing_directions()[i];
        if (want != 0 && d != want) d = 0;
        directions[i] = d;
      }
      model.set_crossings(directions);
    }
    if ((root || (detect && !first)) && log_crossings(t_now)) {
      model.apply_crossings(t_now, x.data());
      settle(t_now);
    }
    if (detect) resolve_zero_surfaces(t_now);
    model.update_discrete(t_now, x.data());
    model.clear_crossings();
    model.clear_hits();
    model.clear_non_finite();
    if (!model.compute_outputs(t_now, x.data())) throw SolverError(t_now, non_finite_message(*model.non_finite()));
  };

  Progress progress(o.t0, o.t_end, o.progress);
  double t = o.t0;
  try {
    x = model.initial_states(o.t0);
    apply_state_values(model, o.initial_values, x);
    if (!model.compute_outputs(o.t0, x.data()))
      throw SolverError(o.t0, non_finite_message(*model.non_finite()));
    process_instant(o.t0, false, true);
    solver->reset(o.t0, x.data());
    double stop = next_stop();
    for (double t_out : times) {
      if (t_out <= o.t0 + eps) {
        record(o.t0);
        continue;
      }
      for (;;) {
        // Integrate to this output time, or to the end of the segment before it.
        const bool inside = t_out < stop - eps;
        const double target = inside ? t_out : stop;
        if (target > t) {
          model.expect_output_at(target);
          solver->advance(target, stop, x.data());
          model.clear_non_finite();
          if (solver->at_root()) {
            t = solver->root_time();
            process_instant(t, true, false);
            solver->reset(t, x.data());
            continue;
          }
        }
        t = target;
        if (inside) break;
        // The segment ends here: a discontinuity, a sample hit or t_end.
        while (next_discontinuity < discontinuities.size() && discontinuities[next_discontinuity] <= t + eps)
          ++next_discontinuity;
        process_instant(t, false, false);
        if (t < o.t_end - eps) solver->reset(t, x.data());
        stop = next_stop();
        if (t_out <= t + eps) break;
      }
      record(t_out);
      // A crossing the solver could not see (its surface was exactly zero when it
      // restarted, and turned back) leaves a mode behind its signal: switch it now.
      if (detect && model.modes_stale(t_out, x.data()) && t_out < o.t_end - eps) {
        ++r.mode_repairs;
        process_instant(t_out, false, false);
        solver->reset(t_out, x.data());
      }
      progress.update(t_out);
    }
  } catch (const SolverError& e) {
    // A non-finite value the solver tripped over explains its failure; one found while
    // recording already is the whole message.
    std::string why = e.what();
    if (model.non_finite()) {
      std::string nf = non_finite_message(*model.non_finite());
      why = why == nf ? nf : nf + " (" + why + ")";
    }
    r.failure = why;
    r.failure_time = e.time();
  }
  model.set_zero_crossing_detection(false);
  model.clear_hits();
  model.clear_crossings();
  r.stats = solver->stats();
  r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace blocksim
