// write_shortest writes exactly what std::to_chars(double) writes (an independent
// implementation: libstdc++'s Ryu), and the text reads back as the same double.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "framework/io/shortest_double.h"

namespace blocksim {
namespace shortest_double_test {

std::string shortest(double v) {
  char buffer[kShortestDoubleRoom];
  return std::string(buffer, write_shortest(buffer, v));
}

std::string reference(double v) {
  char buffer[64];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

void expect_same(double v) {
  const std::string s = shortest(v);
  ASSERT_EQ(s, reference(v)) << std::bit_cast<std::uint64_t>(v);
  if (!std::isfinite(v)) return;
  double back = 0;
  std::from_chars(s.data(), s.data() + s.size(), back);
  ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v)) << s;
}

TEST(ShortestDouble, HandPickedValues) {
  EXPECT_EQ(shortest(0.0), "0");
  EXPECT_EQ(shortest(-0.0), "-0");
  EXPECT_EQ(shortest(0.35), "0.35");
  EXPECT_EQ(shortest(1e5), "1e+05");  // %e is shorter than 100000
  EXPECT_EQ(shortest(123456.0), "123456");
  EXPECT_EQ(shortest(0.001), "0.001");
  EXPECT_EQ(shortest(1e-5), "1e-05");
  EXPECT_EQ(shortest(-2.5), "-2.5");
  EXPECT_EQ(shortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest(5e-324), "5e-324");
  EXPECT_EQ(shortest(-2.2250738585072014e-308), "-2.2250738585072014e-308");
  EXPECT_EQ(shortest(1.7976931348623157e308), "1.7976931348623157e+308");
  EXPECT_EQ(shortest(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(shortest(-std::numeric_limits<double>::infinity()), "-inf");
  for (double v : {std::numeric_limits<double>::quiet_NaN(), 9007199254740993.0, 218470626061754144.0, 1e22, 1e21})
    expect_same(v);
}

TEST(ShortestDouble, AsToCharsOverRandomBitPatternsAndDecimals) {
  std::mt19937_64 random(20261217);
  for (int i = 0; i < 300000; ++i) expect_same(std::bit_cast<double>(random()));
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 200000; ++i) expect_same(unit(random) * std::pow(10.0, static_cast<int>(random() % 44) - 22));
  // Short decimals, as a grid's times and round set points are.
  for (int i = 0; i < 100000; ++i) expect_same(static_cast<double>(i) * 1e-3);
  for (int k = -325; k <= 308; ++k) {
    expect_same(std::pow(10.0, k));
    expect_same(-3 * std::pow(10.0, k));
  }
}

}  // namespace
}  // namespace blocksim
