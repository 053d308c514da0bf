// The named ports of a block of a registered type, for drawing it before the
// diagram it sits in is valid (an editor's diagram mid-edit seldom is). The ports
// of most types are fixed; a few depend on a parameter (Sum's signs, Mux's inputs),
// so the block is built from its texts with every diagram name read as 1, and from
// its defaults when that fails.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "framework/registry.h"

namespace blocksim::serve {

// A block of `type` built from the texts (diagram names read as 1, a stand-in for
// each required parameter left out: "1", or "u" for a text), else from its defaults
// and stand-ins; nullptr when neither builds. `blocksim blocks` shows its ports too.
std::unique_ptr<Block> example_block(const BlockType& type, const std::map<std::string, std::string>& given = {});

// {"inputs": [{"name", "unit"}], "outputs": [...]}, or null when the type is
// unknown or cannot be built even from its defaults.
nlohmann::json block_ports(const std::string& type, const std::map<std::string, std::string>& given);

}  // namespace blocksim::serve
