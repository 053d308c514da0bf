// A diagram file as the editor draws it, read element by element from its XML (the
// flat Diagram forgets the subsystems and how the file was written):
//
//   {"name", "doc", "parameters": [{"name", "value", "unit", "doc", "line"}],
//    "top": LEVEL, "defines": {TYPE: LEVEL + {"name", "doc", "file"}},
//    "simulation": {attribute: text}}
//   LEVEL = {"blocks": [{"name", "type", "kind": "block"|"subsystem", "params": {name: text},
//                        "x", "y" (where written), "line", "ports" (blocks: block_ports())}],
//            "wires": [{"from", "to": [inputs], "line"}], "logs": [{"signal", "as", "unit"}],
//            "inports": [{"name", "unit", "doc"}], "outports": [{"name", "from", "unit", "doc"}]}
//
// The subsystem types come from the file's <define>s and those of the files it
// includes, as far as they lie in the served folder (others are left out).
#pragma once

#include <tinyxml2.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/serve/served_tree.h"

namespace blocksim::serve {

// An included library by its canonical path: parsed (an empty document when it does
// not parse), or nullptr.
using LibraryLookup = std::function<const tinyxml2::XMLDocument*(const std::filesystem::path&)>;

// `file` is where the document was read from (its includes are relative to it); the
// libraries are read from the disk, or come from `library` (the editor's edited ones).
nlohmann::json diagram_view(const tinyxml2::XMLDocument& doc, const std::filesystem::path& file,
                            const ServedTree& tree);
nlohmann::json diagram_view(const tinyxml2::XMLDocument& doc, const std::filesystem::path& file,
                            const ServedTree& tree, const LibraryLookup& library);

// True when attribute `name` of a <block> or <subsystem> is a layout position rather
// than a parameter: x or y, where the type declares no parameter of that name.
bool is_layout_attribute(const std::string& name, bool type_declares_it);

// A <connect>'s `to`: "a.u, b" -> {"a.u", "b"} (blanks trimmed, empty entries dropped).
std::vector<std::string> split_port_list(const std::string& text);

}  // namespace blocksim::serve
