// The sample hits of every discrete rate, in time order: hit k of a rate is at
// offset + k*period, computed by multiplication so that hits of rates that coincide
// (1 ms and 2 ms) land on the same double, or within eps of it.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "framework/model/hybrid_layout.h"

namespace blocksim {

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

}  // namespace blocksim
