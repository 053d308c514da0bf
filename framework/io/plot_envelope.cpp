#include "framework/io/plot_envelope.h"

#include <algorithm>
#include <cmath>

namespace blocksim {

std::vector<size_t> envelope_rows(const std::vector<double>& values, size_t width, size_t columns) {
  const size_t rows = width == 0 ? 0 : values.size() / width;
  std::vector<size_t> kept;
  if (rows <= 4 * columns || columns == 0 || rows < 2) {
    for (size_t r = 0; r < rows; ++r) kept.push_back(r);
    return kept;
  }
  const double t0 = values[0], span = values[(rows - 1) * width] - t0;
  auto column_of = [&](size_t row) {
    if (!(span > 0)) return size_t{0};
    const double slot = std::floor((values[row * width] - t0) / span * static_cast<double>(columns));
    return std::min(columns - 1, static_cast<size_t>(std::max(0.0, slot)));
  };
  for (size_t first = 0; first < rows;) {
    const size_t column = column_of(first);
    size_t last = first;
    while (last + 1 < rows && column_of(last + 1) == column) ++last;
    kept.push_back(first);
    for (size_t s = 1; s < width; ++s) {
      size_t lo = first, hi = first;
      for (size_t r = first; r <= last; ++r) {
        if (values[r * width + s] < values[lo * width + s]) lo = r;
        if (values[r * width + s] > values[hi * width + s]) hi = r;
      }
      kept.push_back(lo);
      kept.push_back(hi);
    }
    kept.push_back(last);
    first = last + 1;
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

}  // namespace blocksim
