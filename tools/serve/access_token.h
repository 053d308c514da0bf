// The secret in the URL `blocksim serve` prints: 32 random bytes from /dev/urandom
// as 64 hex digits. A request carries it as ?token=, the X-Blocksim-Token header, or
// the cookie the server sets on the first page it serves with it.
#pragma once

#include <string>

namespace blocksim::serve {

// Throws IoError when /dev/urandom cannot be read.
std::string random_token();

// Compares in time independent of where the texts first differ.
bool same_token(const std::string& expected, const std::string& given);

}  // namespace blocksim::serve
