#include "framework/io/shortest_double.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

namespace blocksim {
namespace {

constexpr std::uint64_t kPow10[18] = {1ULL,
                                      10ULL,
                                      100ULL,
                                      1000ULL,
                                      10000ULL,
                                      100000ULL,
                                      1000000ULL,
                                      10000000ULL,
                                      100000000ULL,
                                      1000000000ULL,
                                      10000000000ULL,
                                      100000000000ULL,
                                      1000000000000ULL,
                                      10000000000000ULL,
                                      100000000000000ULL,
                                      1000000000000000ULL,
                                      10000000000000000ULL,
                                      100000000000000000ULL};

// "00" "01" ... "99": two digits per division.
struct DigitPairs {
  char c[200];
  constexpr DigitPairs() : c() {
    for (int i = 0; i < 100; ++i) {
      c[2 * i] = static_cast<char>('0' + i / 10);
      c[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
  }
};
constexpr DigitPairs kPairs;

// Decimal digits of 1 <= v < 10^17: log10 from the bit width (1233/4096 ~ log10(2)),
// then one comparison to correct it.
int digit_count(std::uint64_t v) {
  const int t = (std::bit_width(v) * 1233) >> 12;
  return t - (v < kPow10[t]) + 1;
}

void put_pair(char* p, std::uint32_t v) { std::memcpy(p, kPairs.c + 2 * v, 2); }

// Exactly 8 digits of v < 10^8, leading zeros included, in 32-bit arithmetic.
void put_8_digits(char* p, std::uint32_t v) {
  const std::uint32_t high = v / 10000, low = v % 10000;
  put_pair(p, high / 100);
  put_pair(p + 2, high % 100);
  put_pair(p + 4, low / 100);
  put_pair(p + 6, low % 100);
}

// The 17 digits of v < 10^17, leading zeros included.
void put_17_digits(char* p, std::uint64_t v) {
  const std::uint64_t rest = v % kPow10[16];
  p[0] = static_cast<char>('0' + v / kPow10[16]);
  put_8_digits(p + 1, static_cast<std::uint32_t>(rest / kPow10[8]));
  put_8_digits(p + 9, static_cast<std::uint32_t>(rest % kPow10[8]));
}

// Copies of a fixed size compile to a few vector moves; the bytes past the text are
// overwritten by what follows (hence the room write_shortest asks for).
constexpr std::size_t kCopy = 17;

// d[.ddd]e+XX.
char* put_scientific(char* out, const char* d, int n, int exponent) {
  out[0] = d[0];
  char* p = out + 1;
  if (n > 1) {
    *p = '.';
    std::memcpy(p + 1, d + 1, kCopy);
    p += n;
  }
  *p++ = 'e';
  *p++ = exponent < 0 ? '-' : '+';
  const auto e = static_cast<std::uint32_t>(exponent < 0 ? -exponent : exponent);
  if (e >= 100) {
    *p++ = static_cast<char>('0' + e / 100);
    put_pair(p, e % 100);
  } else {
    put_pair(p, e);
  }
  return p + 2;
}

// The digits times 10^exponent in %f style. Only short texts come here (the %e one
// is longer), so there are at most a few zeros to pad with.
char* put_fixed(char* out, const char* d, int n, int exponent) {
  if (exponent >= 0) {
    std::memcpy(out, d, kCopy);
    std::memcpy(out + n, "00000000", 8);
    return out + n + exponent;
  }
  const int whole = n + exponent;  // digits before the point
  if (whole > 0) {
    std::memcpy(out, d, kCopy);
    out[whole] = '.';
    std::memcpy(out + whole + 1, d + whole, kCopy);
    return out + n + 1;
  }
  std::memcpy(out, "0.000000", 8);
  std::memcpy(out + 2 - whole, d, kCopy);
  return out + 2 - whole + n;
}

}  // namespace

char* write_shortest(char* out, double value) {
  if (!std::isfinite(value)) return std::to_chars(out, out + kShortestDoubleRoom, value).ptr;
  if (std::signbit(value)) {
    *out++ = '-';
    value = -value;
  }
  if (value == 0) {
    *out = '0';
    return out + 1;
  }
  // Dragonbox's digits have no trailing zeros, at most 17 of them.
  const auto decimal = fmt::detail::dragonbox::to_decimal(value);
  const std::uint64_t digits = decimal.significand;
  const int exponent = decimal.exponent;
  const int n = digit_count(digits);
  char buffer[17 + kCopy];
  put_17_digits(buffer, digits);
  const char* d = buffer + 17 - n;  // the n significant digits
  const int scientific_exponent = exponent + n - 1;
  const int abs_exponent = scientific_exponent < 0 ? -scientific_exponent : scientific_exponent;
  const int scientific_length = n + (n > 1) + 2 + (abs_exponent >= 100 ? 3 : 2);
  const int fixed_length = exponent >= 0 ? n + exponent : n + exponent > 0 ? n + 1 : 2 - exponent;
  if (fixed_length > scientific_length) return put_scientific(out, d, n, scientific_exponent);
  // An integer from 2^53 on, in %f style, is written with all its exact digits
  // ("218470626061754144", not the shortest "218470626061754140"): rare, left to to_chars.
  if (exponent > 0 && value >= 0x1p53) return std::to_chars(out, out + kShortestDoubleRoom, value).ptr;
  return put_fixed(out, d, n, exponent);
}

}  // namespace blocksim
