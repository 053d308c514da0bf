#include "blocks/sources/time_series.h"

#include <algorithm>
#include <sstream>

#include "framework/error.h"

namespace blocksim::blocks {

TimeSeries::TimeSeries(std::vector<double> times, std::vector<std::vector<double>> values, Interpolation how,
                       const std::string& param)
    : t_(std::move(times)), values_(std::move(values)), how_(how) {
  if (t_.size() < 2)
    throw ParamError(param, "parameter '" + param + "' needs at least 2 samples, got " + std::to_string(t_.size()));
  for (size_t i = 1; i < t_.size(); ++i) {
    std::ostringstream why;
    if (t_[i] < t_[i - 1])
      why << "parameter '" << param << "': time " << t_[i] << " (sample " << i + 1 << ") comes before " << t_[i - 1];
    else if (i >= 2 && t_[i] == t_[i - 1] && t_[i] == t_[i - 2])
      why << "parameter '" << param << "': time " << t_[i] << " appears three times (twice is a jump)";
    if (!why.str().empty()) throw ParamError(param, why.str());
  }
}

size_t TimeSeries::segment(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(it - t_.begin() - 1, 0));
  return std::min(i, t_.size() - 2);
}

double TimeSeries::value(size_t c, double t) const {
  const std::vector<double>& y = values_[c];
  if (t <= t_.front()) return y.front();
  if (t >= t_.back()) return y.back();
  const size_t i = segment(t);
  if (how_ == Interpolation::Hold || t_[i + 1] == t_[i]) return y[i];
  return y[i] + (y[i + 1] - y[i]) * (t - t_[i]) / (t_[i + 1] - t_[i]);
}

double TimeSeries::slope(size_t c, double t) const {
  if (how_ == Interpolation::Hold || t < t_.front() || t >= t_.back()) return 0.0;
  const size_t i = segment(t);
  return t_[i + 1] == t_[i] ? 0.0 : (values_[c][i + 1] - values_[c][i]) / (t_[i + 1] - t_[i]);
}

void TimeSeries::breaks(double t0, double t_end, std::vector<double>& times) const {
  for (size_t i = 0; i < t_.size(); ++i) {
    if (t_[i] < t0 || t_[i] > t_end) continue;
    bool changes = how_ == Interpolation::Hold || i == 0 || i + 1 == t_.size();
    for (size_t c = 0; c < values_.size() && !changes; ++c) {
      const double before = t_[i] == t_[i - 1] ? 0.0 : (values_[c][i] - values_[c][i - 1]) / (t_[i] - t_[i - 1]);
      const double after = t_[i + 1] == t_[i] ? 0.0 : (values_[c][i + 1] - values_[c][i]) / (t_[i + 1] - t_[i]);
      changes = before != after || t_[i] == t_[i - 1] || t_[i + 1] == t_[i];
    }
    if (changes) times.push_back(t_[i]);
  }
}

}  // namespace blocksim::blocks
