// The shortest decimal text that reads back as the same double, exactly as
// std::to_chars(first, last, value) writes it (the C++17 round-trip form: printf's
// %f or %e style, whichever is shorter, %f on a tie; "1e+05", "0.001", "-2.5"), at
// about a third of its cost.
//
// Why not std::to_chars itself: libstdc++ 12 spends about 540 instructions on a
// value (Ryu, then the choice between the styles), and a run's CSV writes 120,000 of
// them for a solve of 160 M (docs/performance.md). fmt's public format_to("{}")
// costs about 490 (its writer handles locales and digit grouping). The digits here
// come from fmt's Dragonbox (fmt::detail::dragonbox::to_decimal, exported by libfmt
// 9: the shortest correctly rounded significand and exponent, about 160
// instructions); the text is written by hand below.
//
// Measured with callgrind over 120,012 values of a cascade run's columns: to_chars
// 543, fmt::format_to 486, double-conversion's ToShortest 1,100, this ~230
// instructions per value.
#pragma once

namespace blocksim {

// The room write_shortest needs at `out`: its longest text is 24 characters
// ("-2.2250738585072014e-308"), but it copies digits in fixed-size blocks and may
// write scratch bytes past the end of the text (never past out + 48).
inline constexpr int kShortestDoubleRoom = 48;

// Writes `value` at `out` (room for kShortestDoubleRoom characters) and returns the
// end of the text: the same characters as std::to_chars(out, out + 48, value), inf
// and nan included.
char* write_shortest(char* out, double value);

}  // namespace blocksim
