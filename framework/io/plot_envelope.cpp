#include "framework/io/plot_envelope.h"

#include <algorithm>
#include <cmath>

#include "framework/io/pixel_columns.h"

namespace blocksim {

std::vector<size_t> envelope_rows(const std::vector<double>& values, size_t width, size_t columns) {
  const size_t rows = width == 0 ? 0 : values.size() / width;
  std::vector<size_t> kept;
  if (rows <= 4 * columns || columns == 0 || rows < 2) {
    for (size_t r = 0; r < rows; ++r) kept.push_back(r);
    return kept;
  }
  const PixelColumns pixels{values[0], values[(rows - 1) * width], columns};
  auto column_of = [&](size_t row) { return pixels.of(values[row * width]); };
  for (size_t first = 0; first < rows;) {
    const size_t column = column_of(first);
    size_t last = first;
    while (last + 1 < rows && column_of(last + 1) == column) ++last;
    kept.push_back(first);
    for (size_t s = 1; s < width; ++s) {
      ColumnExtremes extremes;
      for (size_t r = first; r <= last; ++r) extremes.add(values[r * width + s], r);
      kept.push_back(extremes.low_row);
      kept.push_back(extremes.high_row);
    }
    kept.push_back(last);
    first = last + 1;
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

}  // namespace blocksim
