#include "framework/studies/metrics.h"

#include "framework/studies/metric_accumulators.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace blocksim::metrics {
namespace {

// Every metric needs a proper time axis; a silent NaN or a duplicated time stamp
// would otherwise give a plausible-looking but wrong number.
void check_samples(const char* what, std::span<const double> t, std::span<const double> y) {
  if (t.size() != y.size()) {
    throw std::invalid_argument(std::string("metrics::") + what + ": time and signal differ in length (" +
                                std::to_string(t.size()) + " vs " + std::to_string(y.size()) + " samples)");
  }
  SampleCheck check(what);
  for (std::size_t i = 0; i < t.size(); ++i) check.add(t[i], y[i]);
  check.throw_if_bad();
}

}  // namespace

Step find_step(std::span<const double> t, std::span<const double> r) {
  check_samples("find_step", t, r);
  StepFinder finder;
  for (std::size_t i = 0; i < r.size(); ++i) finder.add(t[i], r[i]);
  return {finder.departure().value_or(t.front()), r.back()};
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> x,
                         double x_ref_final, double x0, double tail_window) {
  check_samples("step_metrics", t, x);
  StepAccumulator step({t.front(), x_ref_final, x0, t.back(), tail_window});
  for (std::size_t i = 0; i < t.size(); ++i) step.add(t[i], x[i]);
  return step.finish();
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> x, const Step& step,
                         double tail_window) {
  check_samples("step_metrics", t, x);
  StepAccumulator figures({step.time, step.final_value, std::nullopt, t.back(), tail_window});
  for (std::size_t i = 0; i < t.size(); ++i) figures.add(t[i], x[i]);
  return figures.finish();
}

namespace {
ErrorIntegrals integrals(const char* what, std::span<const double> t, std::span<const double> e) {
  check_samples(what, t, e);
  ErrorIntegrals sums;
  for (std::size_t i = 0; i < t.size(); ++i) sums.add(t[i], e[i]);
  return sums;
}
}  // namespace

double ise(std::span<const double> t, std::span<const double> e) { return integrals("ise", t, e).ise(); }

double rmse(std::span<const double> t, std::span<const double> e) {
  // MODEL.md 3 / paper eq. 16: RMSE = sqrt(1/T * integral_0^T e^2 dt).
  const ErrorIntegrals sums = integrals("rmse", t, e);
  return std::sqrt(sums.ise() / sums.span());
}

double iae(std::span<const double> t, std::span<const double> e) { return integrals("iae", t, e).iae(); }

double itae(std::span<const double> t, std::span<const double> e) { return integrals("itae", t, e).itae(); }

TravelMetrics travel_metrics(std::span<const double> t, std::span<const double> x, double band_fraction) {
  check_samples("travel_metrics", t, x);
  if (!(band_fraction > 0.0 && band_fraction < 0.5))
    throw std::invalid_argument("metrics::travel_metrics: band_fraction must lie in (0, 0.5)");
  const auto [lowest, highest] = std::minmax_element(x.begin(), x.end());
  const double band = band_fraction * (*highest - *lowest);
  TravelMetrics m;
  const std::size_t n = x.size();
  std::size_t i = 0;
  while (i < n && std::abs(x[i] - x[0]) <= band) ++i;
  if (i == n || band == 0.0) return m;
  const double moved = t[i];
  while (i < n && x[i] < *highest - band) ++i;
  if (i == n) return m;
  m.extend_time = t[i] - moved;
  while (i < n && x[i] >= *highest - band) ++i;
  if (i == n) return m;
  const double left = t[i];
  const double floor = *std::min_element(x.begin() + static_cast<std::ptrdiff_t>(i), x.end());
  while (i < n && x[i] > floor + band) ++i;
  if (i < n) m.retract_time = t[i] - left;
  return m;
}

}  // namespace blocksim::metrics
