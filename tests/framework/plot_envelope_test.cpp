// The min/max envelope per pixel column (framework/io/plot_envelope.h), checked
// against a brute-force scan of the full record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "framework/io/plot_envelope.h"

namespace blocksim {
namespace plot_envelope_test {

// time, a sine with one spike, a ramp: `rows` rows over [0, 10].
std::vector<double> record(size_t rows) {
  std::vector<double> v;
  for (size_t r = 0; r < rows; ++r) {
    const double t = 10.0 * static_cast<double>(r) / static_cast<double>(rows - 1);
    v.insert(v.end(), {t, std::sin(7 * t) + (r == rows / 3 ? 50.0 : 0.0), -t});
  }
  return v;
}

TEST(PlotEnvelope, ShortRecordsKeepEveryRow) {
  const auto v = record(400);
  const auto kept = envelope_rows(v, 3, 100);
  ASSERT_EQ(kept.size(), 400u);
  for (size_t r = 0; r < kept.size(); ++r) EXPECT_EQ(kept[r], r);
}

TEST(PlotEnvelope, EveryColumnKeepsItsExtremesFirstAndLast) {
  const size_t rows = 100001, columns = 200, width = 3;
  const auto v = record(rows);
  const auto kept = envelope_rows(v, width, columns);
  ASSERT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_EQ(std::set<size_t>(kept.begin(), kept.end()).size(), kept.size());
  EXPECT_LE(kept.size(), columns * (2 + 2 * (width - 1)));
  EXPECT_GE(kept.size(), columns * 2);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), rows - 1);
  // Brute force: each column's min and max of each signal is among the kept values.
  // A row's column is floor((t - t0) / (t_end - t0) * columns), the last one closed.
  auto column_of = [&](size_t r) {
    return std::min(columns - 1, static_cast<size_t>(std::floor(v[r * width] / 10.0 * columns)));
  };
  for (size_t s = 1; s < width; ++s) {
    std::vector<double> lo(columns, INFINITY), hi(columns, -INFINITY), kept_lo = lo, kept_hi = hi;
    for (size_t r = 0; r < rows; ++r) {
      lo[column_of(r)] = std::min(lo[column_of(r)], v[r * width + s]);
      hi[column_of(r)] = std::max(hi[column_of(r)], v[r * width + s]);
    }
    for (size_t r : kept) {
      kept_lo[column_of(r)] = std::min(kept_lo[column_of(r)], v[r * width + s]);
      kept_hi[column_of(r)] = std::max(kept_hi[column_of(r)], v[r * width + s]);
    }
    EXPECT_EQ(kept_lo, lo) << "signal " << s;
    EXPECT_EQ(kept_hi, hi) << "signal " << s;
  }
  // The spike survives.
  EXPECT_NE(std::find(kept.begin(), kept.end(), rows / 3), kept.end());
}

TEST(PlotEnvelope, EmptyAndConstantTime) {
  EXPECT_TRUE(envelope_rows({}, 2, 10).empty());
  std::vector<double> same(2 * 1000, 1.0);  // time never moves: one column
  const auto kept = envelope_rows(same, 2, 10);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 999u);
  EXPECT_LE(kept.size(), 4u);
}

}  // namespace
}  // namespace blocksim
