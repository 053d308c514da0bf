#include "framework/simulation/history_recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/error.h"

namespace blocksim {
namespace {

const HistoryBlock* history_block(const BlockInstance& b) { return dynamic_cast<const HistoryBlock*>(b.block.get()); }

// The output that drives input `port` of block `block` (compile() checked there is one).
PortRef driver_of(const Diagram& d, int block, int port) {
  for (const Connection& c : d.connections())
    if (c.to == PortRef{block, port}) return c.from;
  return {};
}

}  // namespace

bool HistoryRecorder::needed(const CompiledModel& model) {
  for (const BlockInstance& b : model.diagram().blocks())
    if (const HistoryBlock* h = history_block(b); h && !h->histories().empty()) return true;
  return false;
}

std::vector<HistoryRecorder::Signal> HistoryRecorder::signals_of(const CompiledModel& model) {
  std::vector<Signal> signals;
  const Diagram& d = model.diagram();
  for (size_t b = 0; b < d.blocks().size(); ++b) {
    const HistoryBlock* h = history_block(d.blocks()[b]);
    if (!h) continue;
    const int block = static_cast<int>(b);
    for (const HistoryDecl& decl : h->histories()) {
      const PortRef port = decl.output ? PortRef{block, decl.port} : driver_of(d, block, decl.port);
      signals.push_back({block, &decl, model.signal(port), model.signal_width(port)});
    }
  }
  return signals;
}

std::vector<HistoryStore::Spec> HistoryRecorder::specs_of(const CompiledModel& model, const std::vector<Signal>& signals) {
  std::vector<HistoryStore::Spec> specs;
  for (const auto& s : signals) {
    const auto& b = model.diagram().blocks()[static_cast<size_t>(s.block)];
    specs.push_back({"block '" + b.path + "' (" + b.type + ")", s.width, s.decl->max_delay, s.decl->max_samples});
  }
  return specs;
}

std::vector<double> HistoryRecorder::stops(const CompiledModel& model, double t0, double t_end) {
  std::vector<double> times = model.discontinuities(t0, t_end);
  if (!needed(model)) return times;
  const std::size_t sources = times.size();
  for (const Signal& s : signals_of(model)) {
    const double tau = s.decl->min_delay;
    if (!(tau > 0 && tau == s.decl->max_delay)) continue;
    for (std::size_t i = 0; i < sources; ++i)
      for (int k = 1; k <= kDelayedCopies && times[i] + k * tau < t_end; ++k) times.push_back(times[i] + k * tau);
  }
  std::sort(times.begin(), times.end());
  const double eps = 1e-12 * std::max(1.0, std::abs(t_end));  // the Simulator's resolution
  std::vector<double> merged;
  for (double t : times)
    if (merged.empty() || t > merged.back() + eps) merged.push_back(t);
  return merged;
}

HistoryRecorder::HistoryRecorder(CompiledModel& model, double eps)
    : model_(model), signals_(signals_of(model)), store_(specs_of(model, signals_), eps),
      x_(static_cast<size_t>(model.num_states())) {
  attach(&store_);
}

HistoryRecorder::~HistoryRecorder() { attach(nullptr); }

void HistoryRecorder::attach(const SignalHistory* store) const {
  int first = 0;
  for (const BlockInstance& b : model_.diagram().blocks())
    if (const HistoryBlock* h = history_block(b)) {
      h->attach_history(store, first);
      first += static_cast<int>(h->histories().size());
    }
}

// CompiledModel::clear_crossings forgets the outputs memo, and between instants no
// crossing is set: the one public way to say that what the blocks read changed.
void HistoryRecorder::history_changed() { model_.clear_crossings(); }

int HistoryRecorder::shortest_delay_block(double& delay) const {
  int block = -1;
  delay = std::numeric_limits<double>::infinity();
  for (const auto& s : signals_)
    if (s.decl->min_delay > 0 && s.decl->min_delay < delay) delay = s.decl->min_delay, block = s.block;
  return block;
}

SolverOptions HistoryRecorder::capped(SolverOptions o, SolverMethod method) const {
  const auto& blocks = model_.diagram().blocks();
  const auto who = [&](int b) {
    const auto& d = blocks[static_cast<size_t>(b)];
    return "block '" + d.path + "' (" + d.type + ")";
  };
  if (method == SolverMethod::Ida) {
    // Chosen for the diagram's algebraic loops, or by the user on a diagram without.
    const std::string why = model_.num_algebraic() > 0
                                ? "this diagram's algebraic loops need ida: break them (a Memory or a delay in the "
                                  "loop) or remove the history block"
                                : "ida does not: choose one of those (the diagram has no algebraic loop)";
    throw InputError(blocks[static_cast<size_t>(signals_.front().block)].where,
                     who(signals_.front().block) + " records a signal history, which needs a solver that reports "
                     "its steps (cvode-bdf, cvode-adams, rk4); " + why);
  }
  double delay = 0;
  const int b = shortest_delay_block(delay);
  if (b < 0 || model_.num_states() == 0) return o;  // nothing integrates: no step to cap
  if (method == SolverMethod::Rk4 && o.fixed_step > delay) {
    std::ostringstream why;
    why << who(b) << ": delay " << delay << " s is shorter than rk4's fixed_step " << o.fixed_step
        << " s; a step may not read its own unaccepted values: set fixed_step <= " << delay;
    throw InputError(blocks[static_cast<size_t>(b)].where, why.str());
  }
  o.max_step = o.max_step > 0 ? std::min(o.max_step, delay) : delay;
  return o;
}

void HistoryRecorder::append_all(double t, bool step_end) {
  for (size_t k = 0; k < signals_.size(); ++k) store_.append(static_cast<int>(k), t, signals_[k].value, step_end);
}

void HistoryRecorder::step_accepted(double t_start, double t_end, const DenseOutput& dense) {
  if (!(t_end > t_start)) return;
  const double left = std::nextafter(t_stop_, -std::numeric_limits<double>::infinity());
  for (int k = 1; k <= 3; ++k) {
    const double t = k == 3 ? t_end : t_start + (t_end - t_start) * k / 3.0;
    dense.state_at(t, x_.data());
    if (!model_.compute_outputs(std::min(t, left), x_.data()))
      throw SolverError(t, "a non-finite value while recording the signal histories");
    append_all(t, k == 3);
  }
  last_dense_ = &dense;
  last_start_ = t_start;
  last_end_ = t_end;
  history_changed();
}

void HistoryRecorder::advanced_without_states(double t_from, double t_to) {
  if (model_.num_states() > 0 || !(t_to > t_from)) return;
  struct NoStates : DenseOutput {
    void state_at(double, double*) const override {}
  } none;
  double cap = 0;
  const double span = t_to - t_from;
  const double pieces = shortest_delay_block(cap) >= 0 ? std::ceil(span / cap - 1e-9) : 1.0;
  const long n = std::max(1L, static_cast<long>(std::min(pieces, 1e9)));
  for (long k = 0; k < n; ++k)
    step_accepted(t_from + span * static_cast<double>(k) / static_cast<double>(n),
                  k + 1 == n ? t_to : t_from + span * static_cast<double>(k + 1) / static_cast<double>(n), none);
  last_dense_ = nullptr;  // `none` ends here
}

void HistoryRecorder::instant_starts(double t) {
  const DenseOutput* cut = last_dense_ && t > last_start_ && t < last_end_ ? last_dense_ : nullptr;
  last_dense_ = nullptr;
  if (cut) {
    store_.truncate_after(last_start_);
    step_accepted(last_start_, t, *cut);
    last_dense_ = nullptr;
  } else {
    store_.truncate_after(t);
  }
  history_changed();
}

void HistoryRecorder::instant_ends(double t, const double* x) {
  if (!model_.compute_outputs(t, x)) throw SolverError(t, "a non-finite value while recording the signal histories");
  append_all(t, true);
  history_changed();
}

}  // namespace blocksim
