#include "tools/serve/diagram_edits.h"

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "framework/error.h"
#include "framework/registry.h"
#include "framework/text.h"
#include "tools/serve/diagram_view.h"
#include "tools/serve/edit_helpers.h"

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

namespace blocksim::serve {

std::string text_of(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string())
    throw InputError("edits: " + where + ": '" + key + "' must be a string");
  return j[key].get<std::string>();
}

namespace {

const XMLNode* last_child(const XMLElement* parent, std::initializer_list<const char*> tags) {
  const XMLNode* last = nullptr;
  for (const auto* c = parent->FirstChildElement(); c; c = c->NextSiblingElement())
    for (const char* tag : tags)
      if (std::string(c->Name()) == tag) last = c;
  return last;
}

}  // namespace

// Inserts `el` after the last of `tags` (else after the last of `fallback`, else
// first after the parameters and includes, else at the end).
void insert_after_last(XMLElement* parent, XMLElement* el, std::initializer_list<const char*> tags,
                       std::initializer_list<const char*> fallback) {
  const XMLNode* after = last_child(parent, tags);
  if (!after) after = last_child(parent, fallback);
  if (!after) after = last_child(parent, {"parameters", "include"});
  if (after) parent->InsertAfterChild(const_cast<XMLNode*>(after), el);
  else parent->InsertEndChild(el);
}

namespace {

void edit_parameters(XMLElement* root, const nlohmann::json& wanted) {
  if (!wanted.is_array()) throw InputError("edits: 'parameters' must be a list");
  std::map<std::string, const nlohmann::json*> by_name;
  for (const auto& p : wanted) by_name[text_of(p, "name", "parameter")] = &p;
  std::set<std::string> present;
  XMLElement* last_group = nullptr;
  for (auto* group = root->FirstChildElement("parameters"); group; group = group->NextSiblingElement("parameters")) {
    last_group = group;
    for (auto* p = group->FirstChildElement("param"); p;) {
      auto* next = p->NextSiblingElement("param");
      const char* name = p->Attribute("name");
      auto it = name ? by_name.find(name) : by_name.end();
      if (it == by_name.end()) {
        group->DeleteChild(p);
      } else {
        const std::string value = text_of(*it->second, "value", std::string("parameter ") + name);
        if (value != (p->Attribute("value") ? p->Attribute("value") : "")) p->SetAttribute("value", value.c_str());
        present.insert(name);
      }
      p = next;
    }
  }
  for (const auto& p : wanted) {
    const std::string name = p["name"].get<std::string>();
    if (present.count(name)) continue;
    if (!last_group) {
      last_group = root->GetDocument()->NewElement("parameters");
      root->InsertFirstChild(last_group);
    }
    XMLElement* el = last_group->InsertNewChildElement("param");
    el->SetAttribute("name", name.c_str());
    el->SetAttribute("value", text_of(p, "value", "parameter " + name).c_str());
    for (const char* extra : {"unit", "doc"})
      if (p.contains(extra) && p[extra].is_string() && !p[extra].get<std::string>().empty())
        el->SetAttribute(extra, p[extra].get<std::string>().c_str());
    present.insert(name);
  }
}

bool takes_position(const nlohmann::json& block) {
  if (block["kind"] != "block") return true;
  const BlockType* type = Registry::instance().find(block["type"].get<std::string>());
  return !type || (!type->schema.find("x") && !type->schema.find("y"));
}

void set_position(XMLElement* el, const nlohmann::json& block) {
  if (!block.contains("x") || !block.contains("y") || !takes_position(block)) return;
  for (const char* axis : {"x", "y"}) {
    if (!block[axis].is_number() || !std::isfinite(block[axis].get<double>()))
      throw InputError("edits: block " + block["name"].get<std::string>() + ": '" + axis + "' must be a number");
    const long value = std::lround(block[axis].get<double>());
    if (!el->Attribute(axis) || el->Attribute(axis) != std::to_string(value)) el->SetAttribute(axis, std::to_string(value).c_str());
  }
}

// The block's parameters as given: changed ones set, missing ones removed.
void set_params(XMLElement* el, const nlohmann::json& block) {
  const nlohmann::json& params = block.contains("params") ? block["params"] : nlohmann::json::object();
  if (!params.is_object()) throw InputError("edits: block " + block["name"].get<std::string>() + ": 'params' must be an object");
  const bool positioned = takes_position(block);
  std::vector<std::string> stale;
  for (const auto* a = el->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    const bool layout = positioned && (name == "x" || name == "y");
    if (name != "type" && name != "name" && !layout && !params.contains(name)) stale.push_back(name);
  }
  for (const auto& name : stale) el->DeleteAttribute(name.c_str());
  for (const auto& [name, value] : params.items()) {
    if (!valid_attribute_name(name)) throw InputError("edits: block " + block["name"].get<std::string>() + ": '" + name + "' is no parameter name");
    if (!value.is_string()) throw InputError("edits: block " + block["name"].get<std::string>() + ": parameter '" + name + "' must be a string");
    const char* now = el->Attribute(name.c_str());
    if (!now || value.get<std::string>() != now) el->SetAttribute(name.c_str(), value.get<std::string>().c_str());
  }
}

XMLElement* new_block_element(tinyxml2::XMLDocument& doc, const nlohmann::json& block) {
  XMLElement* el = doc.NewElement(block["kind"].get<std::string>().c_str());
  el->SetAttribute("type", block["type"].get<std::string>().c_str());
  el->SetAttribute("name", block["name"].get<std::string>().c_str());
  return el;
}

void check_block(const nlohmann::json& block) {
  const std::string name = text_of(block, "name", "block");
  text_of(block, "type", "block " + name);
  const std::string kind = text_of(block, "kind", "block " + name);
  if (kind != "block" && kind != "subsystem") throw InputError("edits: block " + name + ": 'kind' must be block or subsystem");
}

void edit_blocks(XMLElement* root, const nlohmann::json& wanted) {
  if (!wanted.is_array()) throw InputError("edits: 'blocks' must be a list");
  std::map<std::string, const nlohmann::json*> by_name;
  for (const auto& b : wanted) {
    check_block(b);
    by_name[b["name"].get<std::string>()] = &b;
  }
  tinyxml2::XMLDocument& doc = *root->GetDocument();
  std::set<std::string> present;
  for (auto* el = root->FirstChildElement(); el;) {
    auto* next = el->NextSiblingElement();
    const std::string tag = el->Name();
    if (tag == "block" || tag == "subsystem") {
      const char* name = el->Attribute("name");
      auto it = name ? by_name.find(name) : by_name.end();
      if (it == by_name.end() || present.count(name)) {
        root->DeleteChild(el);
      } else {
        const nlohmann::json& b = *it->second;
        XMLElement* target = el;
        if (b["kind"] != tag) {
          target = new_block_element(doc, b);  // a block became a subsystem: a new element in its place
          root->InsertAfterChild(el, target);
          root->DeleteChild(el);
        } else if (b["type"] != (el->Attribute("type") ? el->Attribute("type") : "")) {
          el->SetAttribute("type", b["type"].get<std::string>().c_str());  // another type, or a renamed one
        }
        set_params(target, b);
        set_position(target, b);
        present.insert(name);
      }
    }
    el = next;
  }
  for (const auto& b : wanted) {
    if (present.count(b["name"].get<std::string>())) continue;
    XMLElement* el = new_block_element(doc, b);
    insert_after_last(root, el, {"block", "subsystem"}, {});
    set_params(el, b);
    set_position(el, b);
    present.insert(b["name"].get<std::string>());
  }
}

void edit_wires(XMLElement* root, const nlohmann::json& wanted) {
  if (!wanted.is_array()) throw InputError("edits: 'wires' must be a list");
  std::vector<std::pair<std::string, std::string>> pending;  // (from, to), in the editor's order
  for (const auto& w : wanted) {
    const std::string from = text_of(w, "from", "wire");
    if (!w.contains("to") || !w["to"].is_array()) throw InputError("edits: wire from " + from + ": 'to' must be a list");
    for (const auto& to : w["to"]) {
      if (!to.is_string()) throw InputError("edits: wire from " + from + ": 'to' must list strings");
      pending.emplace_back(from, to.get<std::string>());
    }
  }
  auto take = [&](const std::string& from, const std::string& to) {
    for (auto it = pending.begin(); it != pending.end(); ++it)
      if (it->first == from && it->second == to) return pending.erase(it), true;
    return false;
  };
  for (auto* el = root->FirstChildElement("connect"); el;) {
    auto* next = el->NextSiblingElement("connect");
    const std::string from = el->Attribute("from") ? el->Attribute("from") : "";
    const std::string to = el->Attribute("to") ? el->Attribute("to") : "";
    std::vector<std::string> kept, all = split_port_list(to);
    for (const auto& t : all)
      if (take(from, t)) kept.push_back(t);
    if (kept.empty()) root->DeleteChild(el);
    else if (kept.size() != all.size()) el->SetAttribute("to", join(kept, ", ").c_str());
    el = next;
  }
  tinyxml2::XMLDocument& doc = *root->GetDocument();
  while (!pending.empty()) {
    const std::string from = pending.front().first;
    std::vector<std::string> targets;
    for (auto it = pending.begin(); it != pending.end();)
      if (it->first == from) targets.push_back(it->second), it = pending.erase(it);
      else ++it;
    XMLElement* el = doc.NewElement("connect");
    el->SetAttribute("from", from.c_str());
    el->SetAttribute("to", join(targets, ", ").c_str());
    insert_after_last(root, el, {"connect"}, {"block", "subsystem"});
  }
}

}  // namespace

bool valid_attribute_name(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

void edit_level(XMLElement* level, const nlohmann::json& edits) {
  if (!edits.is_object()) throw InputError("edits: a level must be an object");
  if (edits.contains("parameters")) edit_parameters(level, edits["parameters"]);
  if (edits.contains("blocks")) edit_blocks(level, edits["blocks"]);
  if (edits.contains("wires")) edit_wires(level, edits["wires"]);
  if (edits.contains("inports")) edit_ports(level, "inport", edits["inports"]);
  if (edits.contains("outports")) edit_ports(level, "outport", edits["outports"]);
}

void apply_edits(tinyxml2::XMLDocument& doc, const nlohmann::json& edits) {
  XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "diagram") throw InputError("edits: the file is not a <diagram>");
  if (!edits.is_object()) throw InputError("edits: must be an object");
  for (const char* key : {"inports", "outports"})
    if (edits.contains(key)) throw InputError(std::string("edits: '") + key + "' belong to a subsystem type, not to the diagram");
  edit_level(root, edits);
  if (edits.contains("logs")) edit_logs(root, edits["logs"]);
  if (edits.contains("simulation")) edit_simulation(root, edits["simulation"]);
}

}  // namespace blocksim::serve
