// Fewer rows for a plot that look the same: the min/max envelope per pixel column.
// The time span is cut into `columns` equal slices; in each, the first and last row
// and the rows of every signal's minimum and maximum are kept. A line through the
// kept rows reaches every extreme the full record reaches in each column, so a plot
// `columns` pixels wide draws the same picture (the M4 reduction: Jugel et al.,
// "M4: a visualization-oriented time series data aggregation", VLDB 2014).
#pragma once

#include <cstddef>
#include <vector>

namespace blocksim {

// `values` row-major, `width` values per row, column 0 the time (ascending). Returns
// the kept row indices, ascending: every row when there are at most 4 * columns.
std::vector<size_t> envelope_rows(const std::vector<double>& values, size_t width, size_t columns);

}  // namespace blocksim
