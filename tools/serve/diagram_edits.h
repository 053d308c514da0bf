// The editor's changes applied to the XML document of the file it opened, in place:
// elements the user did not touch keep their attributes, comments and order; only
// what differs is changed, removed or appended. The request names the top level as
// the editor holds it now:
//
//   {"parameters": [{"name", "value", "unit", "doc"}],
//    "blocks": [{"name", "type", "kind": "block"|"subsystem", "params": {name: text}, "x", "y"}],
//    "wires": [{"from", "to": [inputs]}],
//
//    "logs": [{"signal", "as", "unit"}], "simulation": {attribute: text}}
//
// and a subsystem type's inside (edit_level, on its <define>) the same "parameters",
// "blocks" and "wires" (a bare name there may be one of the define's own ports), with
// "inports": [{"name", "unit", "doc"}] and "outports": [{"name", "from", "unit", "doc"}].
// A key left out leaves that part of the file as it is. Positions are written as
// whole-pixel x/y attributes (a block type that declares an x or y parameter keeps
// it, and gets no position). Malformed edits throw InputError naming the field.
#pragma once

#include <tinyxml2.h>

#include <nlohmann/json.hpp>
#include <string>

namespace blocksim::serve {

// The diagram's top level (the root <diagram>).
void apply_edits(tinyxml2::XMLDocument& doc, const nlohmann::json& edits);
// One level: the <diagram> or a <define>.
void edit_level(tinyxml2::XMLElement* level, const nlohmann::json& edits);

// An attribute name the edits may write: a parameter's name, [A-Za-z_][A-Za-z0-9_]*.
bool valid_attribute_name(const std::string& name);

}  // namespace blocksim::serve
