// Text inside HTML (and Graphviz's HTML-like labels): &, <, > and " escaped.
#pragma once

#include <string>

namespace blocksim {

std::string html_escaped(const std::string& text);

}  // namespace blocksim
