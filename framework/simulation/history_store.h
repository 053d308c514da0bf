// The recorded past of the signals blocks declared histories for
// (Block::declare_history): samples of the solver's dense output, interpolated by
// piecewise polynomials, pruned to each history's longest delay. The reading rules
// are SignalHistory's (framework/signal_history.h).
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "framework/signal_history.h"

namespace blocksim {

class HistoryStore final : public SignalHistory {
 public:
  struct Spec {
    std::string owner;     // "block 'loop/delay' (TransportDelay)", for messages
    int width = 1;
    double max_delay = 0;  // [s]
    long max_samples = 0;  // 0: no limit
  };
  // `eps`: the run's time resolution (two times closer than it are one instant).
  HistoryStore(std::vector<Spec> specs, double eps);

  int size() const { return static_cast<int>(h_.size()); }
  // Appends a sample of history k at t (>= its last sample's time); `step_end` marks
  // the end of an accepted step or an event instant. Throws SolverError when the
  // history would pass its max_samples.
  void append(int k, double t, const double* values, bool step_end);
  // Drops every sample later than t: the rest of a step an event cut short.
  void truncate_after(double t);
  // The most samples any history has held, and the samples held now (all histories).
  std::size_t peak_samples() const { return peak_; }
  std::size_t samples() const;

  bool before_start(int k, double t) const override;
  double value_at(int k, int i, double t) const override;
  double slope_at(int k, int i, double t) const override;
  bool previous_step(int k, int i, double t, double& value) const override;

 private:
  struct Track {
    Spec spec;
    std::deque<double> times;
    std::deque<char> ends;
    std::deque<double> values;  // width per sample
    double start = 0;                     // the first sample's time (the run's start), kept after pruning
    double last_end = 0, end_before = 0;  // the last two step ends' times
    int end_count = 0;
  };
  // Drops the samples no read can reach: those before the step end at or before
  // (the previous step end - max_delay); reads come from the step being tried and
  // from output times inside the last accepted step.
  void prune(Track& tr);
  // last_end, end_before and end_count from the samples held.
  static void count_ends(Track& tr);
  // The samples [a, b] whose polynomial value_at reads at t (a == b: a single one).
  static void segment(const Track& tr, double t, std::size_t& a, std::size_t& b);
  // The Lagrange polynomial through samples [a, b] of `tr`, element i, at t, and its slope.
  static double lagrange(const Track& tr, std::size_t a, std::size_t b, int i, double t);
  static double lagrange_slope(const Track& tr, std::size_t a, std::size_t b, int i, double t);

  std::vector<Track> h_;
  double eps_;
  std::size_t peak_ = 0;
};

}  // namespace blocksim
