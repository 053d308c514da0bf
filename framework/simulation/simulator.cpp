#include "framework/simulation/simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/jacobian/analytic_jacobian.h"
#include "framework/simulation/progress.h"
#include "framework/simulation/state_values.h"
#include "framework/simulation/validate.h"

namespace blocksim {
namespace {

// A diagram without states needs no integration.
class AlgebraicOnly : public Solver {
 public:
  void reset(double, const double*) override {}
  void advance(double, double, double*) override {}
  SolverStats stats() const override { return {}; }
  std::string name() const override { return "none (no states)"; }
};

}  // namespace

std::string Simulator::non_finite_message(const NonFinite& nf) {
  std::ostringstream s;
  s << "non-finite " << nf.what << " = " << nf.value << " at t = " << nf.time;
  return s.str();
}

OutputGrid Simulator::checked_output_times(const CompiledModel& model, const SimulationOptions& o, bool keep_rows) {
  OutputGrid times(o);  // validates every setting first
  validate_sample_rates(model, o);
  if (keep_rows) validate_kept_rows(times.size(), model.log_columns().size() + 1);
  return times;
}

std::vector<RowSink*> Simulator::sinks_or_result(std::vector<RowSink*> sinks, SimulationResult& result) {
  result.columns.push_back("time");
  for (const auto& c : model_.log_columns()) result.columns.push_back(c);
  if (sinks.empty()) {
    keep_ = std::make_unique<ResultSink>(result);
    sinks.push_back(keep_.get());
  }
  return sinks;
}

Simulator::Simulator(CompiledModel& model, const SimulationOptions& o, std::vector<RowSink*> sinks)
    : model_(model),
      o_(o),
      times_(checked_output_times(model, o, sinks.empty())),
      width_(model.log_columns().size() + 1),
      rows_(width_, sinks_or_result(std::move(sinks), r_)),
      ode_(model),
      dae_(model),
      discontinuities_(HistoryRecorder::stops(model, o.t0, o.t_end)),
      eps_(1e-12 * std::max(1.0, std::abs(o.t_end))),
      clock_(model.sample_rates(), o.t0, eps_),
      nz_(model.num_zero_crossings()) {
  if (keep_) r_.values.reserve(times_.size() * width_);
  ode_.enable_roots(o.zero_crossing);
  dae_.enable_roots(o.zero_crossing);
  if (HistoryRecorder::needed(model)) history_ = std::make_unique<HistoryRecorder>(model, eps_);
  solver_ = make_solver_for(o.solver);
  // make_solver_for refused the back-ends that cannot serve the histories (IDA).
  if (history_) observe_steps(*solver_, history_.get());
  // Events: the solver locates crossings only when detection is on and it can.
  detect_ = o.zero_crossing && nz_ > 0;
  if (detect_ && !solver_->locates_roots()) {
    detect_ = false;
    // Without states there is nothing to integrate, so nothing to locate: no warning.
    if (model.num_states() > 0)
      r_.warnings.push_back("solver " + r_.solver +
                            " does not locate zero crossings: modes follow their signals and no event is detected");
  }
  if (!detect_ && model.num_conditionals() > 0) refuse_conditionals(model, o);
  const auto nz = static_cast<size_t>(nz_);
  g_before_.resize(nz);
  g_after_.resize(nz);
  g_probe_.resize(nz);
  directions_.resize(nz);
  chatter_.resize(static_cast<size_t>(model.num_blocks()));
  model_.set_zero_crossing_detection(detect_);
}

Simulator::~Simulator() { model_.finish_run(); }

// A conditional subsystem switches where the solver locates its signal's crossing:
// a run that locates none would switch it at whatever instant came next.
void Simulator::refuse_conditionals(const CompiledModel& model, const SimulationOptions& o) {
  const std::string why = !o.zero_crossing           ? "zero-crossing detection is off"
                          : model.num_states() == 0 ? "the diagram has no continuous states, so nothing is integrated"
                                                     : "solver " + r_.solver + " does not locate zero crossings";
  const ConditionalGroup& g = model.conditional(0);
  throw InputError(g.where, describe(g) + " switches at located zero crossings, and this run locates none (" + why +
                                "): use cvode-bdf or cvode-adams with zero-crossing detection on" +
                                (model.num_states() == 0 ? ", and give the diagram a continuous state" : ""));
}

std::unique_ptr<Solver> Simulator::make_solver_for(const SolverOptions& requested) {
  SolverOptions options = requested;
  options.method = solver_method_for(model_, requested);
  if (history_) options = history_->capped(options, options.method);
  std::unique_ptr<Solver> solver = model_.num_algebraic() > 0 ? make_ida_solver(options, dae_)
                                   : model_.num_states() > 0  ? make_solver(options, ode_)
                                                              : std::make_unique<AlgebraicOnly>();
  r_.solver = solver->name();
  r_.linear_solver = solver->linear_solver();
  r_.jacobian = solver->jacobian();
  // CVODE refuses an analytic Jacobian it cannot have; IDA never has one.
  if (options.jacobian == JacobianKind::Analytic && r_.jacobian == "fd") {
    std::string why = AnalyticJacobian::unavailable_reason(model_);
    if (why.empty()) why = "solver " + r_.solver + " uses its own finite differences";
    throw InputError("jacobian 'analytic' is not available: " + why + " (use 'auto' or 'fd')");
  }
  return solver;
}

void Simulator::initialize() {
  t_ = o_.t0;
  x_ = model_.initial_states(o_.t0);
  apply_state_values(model_, o_.initial_values, x_);
  if (!model_.compute_outputs(o_.t0, x_.data())) throw SolverError(o_.t0, non_finite_message(*model_.non_finite()));
  process_instant(o_.t0, false, true);
  solver_->reset(o_.t0, x_.data());
  stop_ = next_stop();
}

void Simulator::advance_to(double t_out) {
  for (;;) {
    throw_if_interrupted();  // between segments; the CVODE back-end checks at every step
    // Integrate to this output time, or to the end of the segment before it.
    const bool inside = t_out < stop_ - eps_;
    const double target = inside ? t_out : stop_;
    if (target > t_) {
      model_.expect_output_at(target);
      if (history_) history_->segment_ends_at(stop_);
      solver_->advance(target, stop_, x_.data());
      if (history_) history_->advanced_without_states(t_, target);
      model_.clear_non_finite();
      if (solver_->at_root()) {
        t_ = solver_->root_time();
        process_instant(t_, true, false);
        solver_->reset(t_, x_.data());
        continue;
      }
    }
    t_ = target;
    if (inside) return;
    // The segment ends here: a discontinuity, a sample hit or t_end.
    while (next_discontinuity_ < discontinuities_.size() && discontinuities_[next_discontinuity_] <= t_ + eps_)
      ++next_discontinuity_;
    process_instant(t_, false, false);
    if (t_ < o_.t_end - eps_) solver_->reset(t_, x_.data());
    stop_ = next_stop();
    if (t_out <= t_ + eps_) return;
  }
}

SimulationResult Simulator::run() {
  start_ = std::chrono::steady_clock::now();
  std::vector<std::string> units{"s"};
  for (const auto& u : model_.log_units()) units.push_back(u);
  rows_.begin(r_.columns, units);
  try {
    initialize();
    record_rows();
  } catch (const SolverError& e) {
    fail(e);
  } catch (const Interrupted& e) {
    r_.interrupted = e.signal();  // the rows so far are the result
  }
  rows_.flush();
  r_.streamed_rows = rows_.rows_written();
  r_.stats = solver_->stats();
  r_.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return std::move(r_);
}

// A row at every output time; stops early (Interrupted) when asked to.
void Simulator::record_rows() {
  Progress progress(o_.t0, o_.t_end, o_.progress);
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const double t_out = times_[k];
    if (t_out <= o_.t0 + eps_) {
      record(o_.t0);
      if (!row_accepted()) break;
      continue;
    }
    throw_if_interrupted();
    advance_to(t_out);
    record(t_out);
    if (!row_accepted()) break;
    repair_modes(t_out);
    if (k % 64 == 0 && progress.due()) progress.update(t_out, solver_->stats().steps);
  }
}

void Simulator::fail(const SolverError& e) {
  // A non-finite value the solver tripped over explains its failure; one found while
  // recording already is the whole message.
  std::string why = e.what();
  if (model_.non_finite()) {
    std::string nf = non_finite_message(*model_.non_finite());
    why = why == nf ? nf : nf + " (" + why + ")";
  }
  r_.failure = why;
  r_.failure_time = e.time();
}

void Simulator::record(double t) {
  if (!model_.compute_row_outputs(t, x_.data())) throw SolverError(t, non_finite_message(*model_.non_finite()));
  double* row = rows_.next_row();
  row[0] = t;
  model_.read_logs(row + 1);
  last_row_ = row;
  r_.end_time = t;
}

bool Simulator::row_accepted() {
  if (!observer_) return true;
  const std::span<const double> row(last_row_, width_);  // in the row buffer until its next flush
  if (observer_(row)) return true;
  stopped_ = true;
  return false;
}

// A crossing the solver could not see (its surface was exactly zero when it
// restarted, and turned back) leaves a mode behind its signal: switch it now. Only a
// segment that started with a surface at zero can have one, so only there are the
// modes asked (zero_at_restart_, from resolve_zero_surfaces).
void Simulator::repair_modes(double t_out) {
  if (!detect_ || !zero_at_restart_ || !(t_out < o_.t_end - eps_) || !model_.modes_stale(t_out, x_.data())) return;
  ++r_.mode_repairs;
  process_instant(t_out, false, false);
  solver_->reset(t_out, x_.data());
}

double Simulator::next_stop() const {
  double s = std::min(o_.t_end, clock_.next());
  if (next_discontinuity_ < discontinuities_.size()) s = std::min(s, discontinuities_[next_discontinuity_]);
  return s;
}

}  // namespace blocksim
