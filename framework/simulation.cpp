#include "framework/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "framework/error.h"
#include "framework/jacobian_sparsity.h"
#include "framework/model_dae.h"
#include "framework/progress.h"

namespace blocksim {
namespace {

// The compiled model as the solver's ODE. A non-finite value is reported as
// recoverable so CVODE may retry with a smaller step; if it cannot, the model's
// record of the value names the block and port.
class ModelProblem : public OdeProblem {
 public:
  explicit ModelProblem(CompiledModel& m) : model_(m) {}
  int size() const override { return model_.num_states(); }
  int rhs(double t, const double* x, double* dx) override {
    return model_.compute_derivatives(t, x, dx) ? 0 : 1;
  }
  const std::vector<double>& nominals() const override { return model_.state_nominals(); }
  const std::vector<std::string>& state_names() const override { return model_.state_names(); }
  // Built when a band or sparse linear solver first asks.
  const SparsityPattern* jacobian_pattern() override {
    if (!pattern_) pattern_ = jacobian_sparsity(model_);
    return &*pattern_;
  }

 private:
  CompiledModel& model_;
  std::optional<SparsityPattern> pattern_;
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
  r.values.reserve(times.size() * width);

  ModelProblem problem(model);
  // A model with algebraic loops runs on IDA, as the DAE of its states and loop unknowns.
  ModelDae dae(model);
  SolverOptions solver_options = o.solver;
  solver_options.method = solver_method_for(model, o.solver);
  std::unique_ptr<Solver> solver = model.num_algebraic() > 0 ? make_ida_solver(solver_options, dae)
                                   : model.num_states() > 0  ? make_solver(solver_options, problem)
                                                             : std::make_unique<AlgebraicOnly>();
  r.solver = solver->name();
  r.linear_solver = solver->linear_solver();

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

  // Segment ends: each discontinuity, then t_end.
  std::vector<double> stops = model.discontinuities(o.t0, o.t_end);
  stops.push_back(o.t_end);
  const double eps = 1e-12 * std::max(1.0, std::abs(o.t_end));

  Progress progress(o.t0, o.t_end, o.progress);
  double t = o.t0;
  try {
    x = model.initial_states(o.t0);
    if (!model.compute_outputs(o.t0, x.data()))
      throw SolverError(o.t0, non_finite_message(*model.non_finite()));
    solver->reset(o.t0, x.data());
    size_t stop = 0;
    for (double t_out : times) {
      if (t_out <= o.t0 + eps) {
        record(o.t0);
        continue;
      }
      // Finish every segment that ends before this output time, restarting after it.
      while (t_out > stops[stop] + eps) {
        if (std::abs(t - stops[stop]) > eps) solver->advance(stops[stop], stops[stop], x.data());
        t = stops[stop];
        model.clear_non_finite();
        solver->reset(t, x.data());
        ++stop;
      }
      solver->advance(t_out, stops[stop], x.data());
      t = t_out;
      model.clear_non_finite();
      record(t_out);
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
  r.stats = solver->stats();
  r.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace blocksim
