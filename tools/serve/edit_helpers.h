// What the edits of the parts of a diagram share (diagram_edits.cpp, port_log_edits.cpp),
// and with the editor's view of a diagram (diagram_view.cpp).
#pragma once

#include <tinyxml2.h>

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace blocksim::serve {

// The attribute's text, "" when the element does not have it.
inline std::string attr(const tinyxml2::XMLElement* el, const char* name) {
  const char* value = el->Attribute(name);
  return value ? value : "";
}

// j[key] as a string; InputError "edits: WHERE: 'KEY' must be a string" otherwise.
std::string text_of(const nlohmann::json& j, const char* key, const std::string& where);

// Inserts `el` after the last child tagged one of `tags` (else of `fallback`, else
// after the parameters and includes, else at the end).
void insert_after_last(tinyxml2::XMLElement* parent, tinyxml2::XMLElement* el, std::initializer_list<const char*> tags,
                       std::initializer_list<const char*> fallback);

// A define's <inport>s or <outport>s (`tag`) as listed: [{"name", "unit", "doc", "from"
// (outports)}], matched by name; their order is that of the list.
void edit_ports(tinyxml2::XMLElement* level, const char* tag, const nlohmann::json& wanted);
// The diagram's <log>s as listed: [{"signal", "as", "unit"}], in that order (the CSV's).
void edit_logs(tinyxml2::XMLElement* root, const nlohmann::json& wanted);
// The <simulation> attributes as given ({name: text}); those left out are removed.
void edit_simulation(tinyxml2::XMLElement* root, const nlohmann::json& wanted);

}  // namespace blocksim::serve
