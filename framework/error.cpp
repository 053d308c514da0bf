#include "framework/error.h"

namespace blocksim {

std::string SourceLocation::prefix() const {
  if (file.empty()) return "";
  if (line <= 0) return file + ": ";
  return file + ":" + std::to_string(line) + ": ";
}

InputError::InputError(const SourceLocation& where, const std::string& message)
    : std::runtime_error(where.prefix() + "error: " + message), where_(where), message_(message) {}

}  // namespace blocksim
