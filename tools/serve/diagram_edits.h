// The editor's changes applied to the XML document of the file it opened, in place:
// elements the user did not touch keep their attributes, comments and order; only
// what differs is changed, removed or appended. The request names the top level as
// the editor holds it now:
//
//   {"parameters": [{"name", "value", "unit", "doc"}],
//    "blocks": [{"name", "type", "kind": "block"|"subsystem", "params": {name: text}, "x", "y"}],
//    "wires": [{"from", "to": [inputs]}]}
//
// A key left out leaves that part of the file as it is. Positions are written as
// whole-pixel x/y attributes (a block type that declares an x or y parameter keeps
// it, and gets no position). Malformed edits throw InputError naming the field.
#pragma once

#include <tinyxml2.h>

#include <nlohmann/json.hpp>
#include <string>

namespace blocksim::serve {

void apply_edits(tinyxml2::XMLDocument& doc, const nlohmann::json& edits);

// The document as text, indented two spaces a level as the shipped diagrams are.
std::string document_text(const tinyxml2::XMLDocument& doc);

}  // namespace blocksim::serve
