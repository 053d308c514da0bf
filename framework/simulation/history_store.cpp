#include "framework/simulation/history_store.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/error.h"

namespace blocksim {

HistoryStore::HistoryStore(std::vector<Spec> specs, double eps) : eps_(eps) {
  for (Spec& s : specs) h_.push_back(Track{std::move(s), {}, {}, {}});
}

void HistoryStore::append(int k, double t, const double* values, bool step_end) {
  Track& tr = h_[static_cast<std::size_t>(k)];
  if (tr.spec.max_samples > 0 && static_cast<long>(tr.times.size()) >= tr.spec.max_samples) {
    std::ostringstream why;
    why << tr.spec.owner << ": the history needs more than buffer_limit = " << tr.spec.max_samples
        << " samples (" << tr.spec.max_delay << " s of delay at the solver's steps); raise buffer_limit or max_step";
    throw SolverError(t, why.str());
  }
  if (tr.times.empty()) tr.start = t;
  tr.times.push_back(t);
  tr.ends.push_back(step_end ? 1 : 0);
  tr.values.insert(tr.values.end(), values, values + tr.spec.width);
  if (step_end) {
    tr.end_before = tr.end_count > 0 ? tr.last_end : t;
    tr.last_end = t;
    ++tr.end_count;
    prune(tr);
  }
  peak_ = std::max(peak_, tr.times.size());
}

void HistoryStore::prune(Track& tr) {
  const double keep_from = tr.end_before - tr.spec.max_delay - eps_;
  const auto w = static_cast<std::size_t>(tr.spec.width);
  for (;;) {
    // The first step end after the front sample: everything before it may go once it
    // is itself old enough (the segment starting there still covers keep_from).
    std::size_t e = 1;
    while (e < tr.times.size() && !tr.ends[e]) ++e;
    if (e >= tr.times.size() || tr.times[e] > keep_from) return;
    tr.times.erase(tr.times.begin(), tr.times.begin() + static_cast<std::ptrdiff_t>(e));
    tr.ends.erase(tr.ends.begin(), tr.ends.begin() + static_cast<std::ptrdiff_t>(e));
    tr.values.erase(tr.values.begin(), tr.values.begin() + static_cast<std::ptrdiff_t>(e * w));
  }
}

void HistoryStore::truncate_after(double t) {
  for (Track& tr : h_) {
    std::size_t n = tr.times.size();
    while (n > 0 && tr.times[n - 1] > t) --n;
    if (n == tr.times.size()) continue;
    tr.times.resize(n);
    tr.ends.resize(n);
    tr.values.resize(n * static_cast<std::size_t>(tr.spec.width));
    count_ends(tr);
  }
}

void HistoryStore::count_ends(Track& tr) {
  tr.end_count = 0;
  for (std::size_t k = tr.times.size(); k-- > 0 && tr.end_count < 2;) {
    if (!tr.ends[k]) continue;
    (tr.end_count == 0 ? tr.last_end : tr.end_before) = tr.times[k];
    ++tr.end_count;
  }
  if (tr.end_count == 1) tr.end_before = tr.last_end;
}

std::size_t HistoryStore::samples() const {
  std::size_t n = 0;
  for (const Track& tr : h_) n += tr.times.size();
  return n;
}

bool HistoryStore::before_start(int k, double t) const {
  const Track& tr = h_[static_cast<std::size_t>(k)];
  if (tr.times.empty()) return true;
  // A few ulps of slack: t0 + tau - tau must not fall before t0 by rounding.
  const double t0 = tr.start;
  return t < t0 - 4 * std::numeric_limits<double>::epsilon() * std::abs(t0);
}

double HistoryStore::lagrange(const Track& tr, std::size_t a, std::size_t b, int i, double t) {
  const auto w = static_cast<std::size_t>(tr.spec.width);
  double sum = 0;
  for (std::size_t j = a; j <= b; ++j) {
    double basis = 1;
    for (std::size_t m = a; m <= b; ++m)
      if (m != j) basis *= (t - tr.times[m]) / (tr.times[j] - tr.times[m]);
    sum += basis * tr.values[j * w + static_cast<std::size_t>(i)];
  }
  return sum;
}

void HistoryStore::segment(const Track& tr, double t, std::size_t& a, std::size_t& b) {
  const std::size_t n = tr.times.size();
  // The sample at or before t (the later one at a jump), then the step ends around it.
  const auto j = static_cast<std::size_t>(std::upper_bound(tr.times.begin(), tr.times.end(), t) - tr.times.begin());
  const std::size_t at = j == 0 ? 0 : j - 1;
  a = at;
  while (a > 0 && !tr.ends[a]) --a;
  b = std::min(at + 1, n - 1);
  while (b + 1 < n && !tr.ends[b]) ++b;
  // Past the last sample: the last step's polynomial, extrapolated.
  if (j == n && n > 1) {
    b = n - 1;
    a = b - 1;
    while (a > 0 && !tr.ends[a]) --a;
  }
  if (tr.times[b] == tr.times[a]) a = b;  // a jump: the later value, held
}

double HistoryStore::value_at(int k, int i, double t) const {
  const Track& tr = h_[static_cast<std::size_t>(k)];
  if (tr.times.empty()) return 0;
  std::size_t a = 0, b = 0;
  segment(tr, t, a, b);
  if (a == b) return tr.values[b * static_cast<std::size_t>(tr.spec.width) + static_cast<std::size_t>(i)];
  return lagrange(tr, a, b, i, t);
}

double HistoryStore::slope_at(int k, int i, double t) const {
  const Track& tr = h_[static_cast<std::size_t>(k)];
  if (tr.times.empty()) return 0;
  std::size_t a = 0, b = 0;
  segment(tr, t, a, b);
  return a == b ? 0.0 : lagrange_slope(tr, a, b, i, t);
}

double HistoryStore::lagrange_slope(const Track& tr, std::size_t a, std::size_t b, int i, double t) {
  const auto w = static_cast<std::size_t>(tr.spec.width);
  double sum = 0;
  for (std::size_t j = a; j <= b; ++j) {
    // d/dt of basis j: the sum over l != j of 1/(t_j - t_l) times the other factors.
    double basis_slope = 0;
    for (std::size_t l = a; l <= b; ++l) {
      if (l == j) continue;
      double term = 1 / (tr.times[j] - tr.times[l]);
      for (std::size_t m = a; m <= b; ++m)
        if (m != j && m != l) term *= (t - tr.times[m]) / (tr.times[j] - tr.times[m]);
      basis_slope += term;
    }
    sum += basis_slope * tr.values[j * w + static_cast<std::size_t>(i)];
  }
  return sum;
}

bool HistoryStore::previous_step(int k, int i, double t, double& value) const {
  const Track& tr = h_[static_cast<std::size_t>(k)];
  std::size_t j = static_cast<std::size_t>(std::lower_bound(tr.times.begin(), tr.times.end(), t - eps_) - tr.times.begin());
  while (j > 0 && !tr.ends[j - 1]) --j;
  if (j == 0) return false;
  value = tr.values[(j - 1) * static_cast<std::size_t>(tr.spec.width) + static_cast<std::size_t>(i)];
  return true;
}

}  // namespace blocksim
