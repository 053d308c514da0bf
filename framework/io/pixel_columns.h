// A pixel column's min and max: the one definition behind both min/max envelopes of
// a plot, the row indices of an in-memory record (plot_envelope.h, the HTML report)
// and the buckets of a streamed run (envelope.h, run --plot/--report). The span
// [from, to] is cut into `count` equal columns; in each, a signal's smallest and
// largest values are kept with the row each came first at, which orders them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace blocksim {

struct PixelColumns {
  double from = 0.0, to = 0.0;
  std::size_t count = 1;
  // floor((t - from) / (to - from) * count), the last column closed; 0 for an empty span.
  std::size_t of(double t) const {
    if (!(to > from)) return 0;
    const double slot = std::floor((t - from) / (to - from) * static_cast<double>(count));
    return std::min(count - 1, static_cast<std::size_t>(std::max(0.0, slot)));
  }
};

// One signal's extremes in one pixel column; a tie keeps the earlier row.
struct ColumnExtremes {
  double low = 0.0, high = 0.0;
  std::size_t low_row = 0, high_row = 0;
  bool empty = true;
  void add(double value, std::size_t row) {
    if (empty || value < low) low = value, low_row = row;
    if (empty || value > high) high = value, high_row = row;
    empty = false;
  }
  bool low_first() const { return low_row <= high_row; }
};

}  // namespace blocksim
