// Small string helpers that error messages, the loader and the command line all
// need: trimming white space, joining names into a list, numbers in messages.
#pragma once

#include <iterator>
#include <string>
#include <string_view>

namespace blocksim {

// `text` without leading and trailing white space (space, tab, CR, LF); the view
// into `text` for the hot paths that must not allocate.
std::string_view trim_view(std::string_view text);
inline std::string trim(std::string_view text) { return std::string(trim_view(text)); }

// True when `name` is an identifier: a letter or '_', then letters, digits and '_'
// (block, port and parameter names). A loop, not std::regex: libstdc++'s regex
// recurses once per character, and a name of a few hundred thousand letters
// overflowed the stack.
inline bool is_identifier(std::string_view name) {
  auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (name.empty() || !letter(name.front())) return false;
  for (char c : name)
    if (!letter(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

// `v` as an error message shows it: six significant digits, as std::ostream prints
// a double ("0.5", "1e-09", "inf"); format_number (framework/io) gives the shortest
// text that reads back exactly, for files.
std::string message_number(double v);

// The items, each passed through `format`, with `separator` between them:
// join(names) gives "a, b, c"; join(pairs, " ", [](auto& p) { ... }) formats each.
template <typename Range, typename Format>
std::string join(const Range& items, std::string_view separator, Format format) {
  std::string out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += separator;
    first = false;
    out += format(item);
  }
  return out;
}

template <typename Range>
std::string join(const Range& items, std::string_view separator = ", ") {
  return join(items, separator, [](const auto& item) -> const auto& { return item; });
}

// join(items) (each through `format`), or `if_empty` when there are none:
// "(parameters: none)".
template <typename Range, typename Format>
std::string join_or(const Range& items, std::string_view if_empty, Format format) {
  if (std::begin(items) == std::end(items)) return std::string(if_empty);
  return join(items, ", ", format);
}

template <typename Range>
std::string join_or(const Range& items, std::string_view if_empty) {
  return join_or(items, if_empty, [](const auto& item) -> const auto& { return item; });
}

}  // namespace blocksim
