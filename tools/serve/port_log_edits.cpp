#include <map>
#include <string>
#include <vector>

#include "framework/error.h"
#include "tools/serve/diagram_edits.h"
#include "tools/serve/edit_helpers.h"

using tinyxml2::XMLElement;

namespace blocksim::serve {

namespace {

// Sets the optional text attributes `names` of `el` from `item`: changed ones set,
// empty or missing ones removed.
void set_optional(XMLElement* el, const nlohmann::json& item, std::initializer_list<const char*> names,
                  const std::string& where) {
  for (const char* name : names) {
    std::string value;
    if (item.contains(name)) value = text_of(item, name, where);
    if (value.empty()) el->DeleteAttribute(name);
    else if (attr(el, name) != value) el->SetAttribute(name, value.c_str());
  }
}

XMLElement* last_of(XMLElement* level, const char* tag) {
  XMLElement* last = nullptr;
  for (auto* el = level->FirstChildElement(tag); el; el = el->NextSiblingElement(tag)) last = el;
  return last;
}

// Puts `elements` (children of `level`) in that order: the first stays where it is,
// each other one goes right after the one before it unless it already follows it.
void order_after_first(XMLElement* level, const std::vector<XMLElement*>& elements) {
  for (size_t i = 1; i < elements.size(); ++i)
    if (elements[i - 1]->NextSiblingElement() != elements[i]) level->InsertAfterChild(elements[i - 1], elements[i]);
}

// The kept or new elements of `tag` under `level` for each entry of `wanted`, in its
// order; `key` names an entry (two entries with one key are an error), `make` fills a new one.
// A new first element of `tag` goes after the last of them, else where `place_first` puts it.
template <class Key, class Make, class Place>
std::vector<XMLElement*> match_children(XMLElement* level, const char* tag, const nlohmann::json& wanted, Key key,
                                        Make make, Place place_first) {
  std::map<std::string, XMLElement*> existing;
  for (auto* el = level->FirstChildElement(tag); el;) {
    auto* next = el->NextSiblingElement(tag);
    const std::string k = key(el);
    bool wanted_here = false;
    for (const auto& w : wanted) wanted_here = wanted_here || key(w) == k;
    if (!wanted_here || existing.count(k)) level->DeleteChild(el);
    else existing[k] = el;
    el = next;
  }
  std::vector<XMLElement*> out;
  std::map<std::string, bool> seen;
  for (const auto& w : wanted) {
    const std::string k = key(w);
    if (seen[k]) throw InputError(std::string("edits: two <") + tag + "> entries for " + k);
    seen[k] = true;
    XMLElement* el = existing.count(k) ? existing[k] : nullptr;
    if (!el) {
      el = level->GetDocument()->NewElement(tag);
      if (!out.empty()) level->InsertAfterChild(out.back(), el);
      else if (XMLElement* last = last_of(level, tag)) level->InsertAfterChild(last, el);
      else place_first(el);
    }
    make(el, w);
    out.push_back(el);
  }
  return out;
}

}  // namespace

void edit_ports(XMLElement* level, const char* tag, const nlohmann::json& wanted) {
  if (!wanted.is_array()) throw InputError(std::string("edits: '") + tag + "s' must be a list");
  const bool out = std::string(tag) == "outport";
  for (const auto& p : wanted) text_of(p, "name", tag);
  auto key = [](const auto& x) {
    if constexpr (std::is_pointer_v<std::decay_t<decltype(x)>>) return attr(x, "name");
    else return x["name"].template get<std::string>();
  };
  auto make = [&](XMLElement* el, const nlohmann::json& p) {
    const std::string name = p["name"].get<std::string>();
    if (attr(el, "name") != name) el->SetAttribute("name", name.c_str());
    if (out) set_optional(el, p, {"from"}, "outport " + name);
    set_optional(el, p, {"unit", "doc"}, std::string(tag) + " " + name);
  };
  // Inports open a define (after its parameters), outports close it.
  auto place = [&](XMLElement* el) {
    if (out) insert_after_last(level, el, {"connect"}, {"block", "subsystem"});
    else if (XMLElement* params = last_of(level, "parameters")) level->InsertAfterChild(params, el);
    else level->InsertFirstChild(el);
  };
  const auto elements = match_children(level, tag, wanted, key, make, place);
  order_after_first(level, elements);
}

void edit_logs(XMLElement* root, const nlohmann::json& wanted) {
  if (!wanted.is_array()) throw InputError("edits: 'logs' must be a list");
  for (const auto& l : wanted) text_of(l, "signal", "log");
  // A log is known by its column: the name it goes by, else its signal.
  auto key = [](const auto& x) -> std::string {
    if constexpr (std::is_pointer_v<std::decay_t<decltype(x)>>) {
      const std::string as = attr(x, "as");
      return as.empty() ? attr(x, "signal") : as;
    } else {
      const std::string as = x.contains("as") && x["as"].is_string() ? x["as"].template get<std::string>() : "";
      return as.empty() ? x["signal"].template get<std::string>() : as;
    }
  };
  auto make = [](XMLElement* el, const nlohmann::json& l) {
    const std::string signal = l["signal"].get<std::string>();
    if (attr(el, "signal") != signal) el->SetAttribute("signal", signal.c_str());
    set_optional(el, l, {"as", "unit"}, "log " + signal);
  };
  auto place = [&](XMLElement* el) { insert_after_last(root, el, {"connect"}, {"block", "subsystem"}); };
  order_after_first(root, match_children(root, "log", wanted, key, make, place));
}

void edit_simulation(XMLElement* root, const nlohmann::json& wanted) {
  if (!wanted.is_object()) throw InputError("edits: 'simulation' must be an object of texts");
  XMLElement* sim = root->FirstChildElement("simulation");
  if (!sim) {
    if (wanted.empty()) return;
    sim = root->GetDocument()->NewElement("simulation");
    insert_after_last(root, sim, {"log"}, {"connect", "block", "subsystem"});
  }
  std::vector<std::string> stale;
  for (const auto* a = sim->FirstAttribute(); a; a = a->Next())
    if (!wanted.contains(a->Name())) stale.push_back(a->Name());
  for (const auto& name : stale) sim->DeleteAttribute(name.c_str());
  for (const auto& [name, value] : wanted.items()) {
    if (!valid_attribute_name(name)) throw InputError("edits: simulation: '" + name + "' is no setting name");
    if (!value.is_string()) throw InputError("edits: simulation: '" + name + "' must be a string");
    if (attr(sim, name.c_str()) != value.get<std::string>()) sim->SetAttribute(name.c_str(), value.get<std::string>().c_str());
  }
}

}  // namespace blocksim::serve
