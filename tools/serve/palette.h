// The editor's palette: every registered block type (built in and from loaded block
// libraries) with its library, doc, ports and parameters (kind, unit, default, doc),
// read from the registry as `blocksim blocks` reads it.
#pragma once

#include <nlohmann/json.hpp>

namespace blocksim::serve {

// [{"type", "library", "doc", "ports": block_ports(), "params": [{"name", "kind",
// "unit", "default" (null when required), "doc"}]}], sorted by library, then type.
nlohmann::json palette_json();

}  // namespace blocksim::serve
