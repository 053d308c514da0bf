#include "framework/text.h"

#include <sstream>

namespace blocksim {

std::string_view trim_view(std::string_view text) {
  constexpr std::string_view space = " \t\r\n";
  const auto first = text.find_first_not_of(space);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(space) - first + 1);
}

std::string message_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace blocksim
