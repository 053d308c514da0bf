// The error for a malformed command-line option value, in the one form every option
// parser of the CLI uses: "--vary 'K=1:x': the upper bound is not a number".
#pragma once

#include <string>

#include "framework/error.h"

namespace blocksim::cli {

inline InputError option_error(const std::string& option, const std::string& text, const std::string& why) {
  return InputError(option + " '" + text + "': " + why);
}

}  // namespace blocksim::cli
