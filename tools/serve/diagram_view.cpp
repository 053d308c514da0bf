#include "tools/serve/diagram_view.h"

#include <cstdlib>
#include <map>
#include <memory>
#include <set>

#include "framework/registry.h"
#include "framework/text.h"
#include "tools/serve/block_ports.h"
#include "tools/serve/edit_helpers.h"

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace blocksim::serve {

bool is_layout_attribute(const std::string& name, bool type_declares_it) {
  return (name == "x" || name == "y") && !type_declares_it;
}

std::vector<std::string> split_port_list(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    std::string part = trim(std::string_view(text).substr(start, comma - start));
    if (!part.empty()) parts.push_back(std::move(part));
    start = comma + 1;
  }
  return parts;
}

namespace {

nlohmann::json parameters_of(const XMLElement* level) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto* group = level->FirstChildElement("parameters"); group; group = group->NextSiblingElement("parameters"))
    for (const auto* p = group->FirstChildElement("param"); p; p = p->NextSiblingElement("param"))
      params.push_back({{"name", attr(p, "name")}, {"value", attr(p, "value")}, {"unit", attr(p, "unit")},
                        {"doc", attr(p, "doc")}, {"line", p->GetLineNum()}});
  return params;
}

bool declares(const std::string& kind, const std::string& type, const std::string& name, const nlohmann::json& defines) {
  if (kind == "block") {
    const BlockType* t = Registry::instance().find(type);
    return t && t->schema.find(name);
  }
  if (!defines.contains(type)) return false;
  for (const auto& p : defines[type]["parameters"])
    if (p["name"] == name) return true;
  return false;
}

nlohmann::json node_of(const XMLElement* el, const nlohmann::json& defines) {
  const std::string kind = el->Name(), type = attr(el, "type");
  nlohmann::json node{{"name", attr(el, "name")}, {"type", type}, {"kind", kind}, {"line", el->GetLineNum()}};
  nlohmann::json params = nlohmann::json::object();
  std::map<std::string, std::string> texts;
  for (const auto* a = el->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (name == "type" || name == "name") continue;
    if (is_layout_attribute(name, declares(kind, type, name, defines))) {
      char* end = nullptr;
      const double v = std::strtod(a->Value(), &end);
      if (end != a->Value() && *end == '\0') node[name] = v;
      continue;
    }
    params[name] = a->Value();
    texts[name] = a->Value();
  }
  node["params"] = params;
  if (kind == "block") node["ports"] = block_ports(type, texts);
  return node;
}

nlohmann::json level_of(const XMLElement* level, const nlohmann::json& defines) {
  nlohmann::json blocks = nlohmann::json::array(), wires = nlohmann::json::array(), logs = nlohmann::json::array(),
                 inports = nlohmann::json::array(), outports = nlohmann::json::array();
  for (const auto* c = level->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->Name();
    if (tag == "block" || tag == "subsystem") blocks.push_back(node_of(c, defines));
    else if (tag == "connect")
      wires.push_back({{"from", attr(c, "from")}, {"to", split_port_list(attr(c, "to"))}, {"line", c->GetLineNum()}});
    else if (tag == "log")
      logs.push_back({{"signal", attr(c, "signal")}, {"as", attr(c, "as")}, {"unit", attr(c, "unit")}});
    else if (tag == "inport")
      inports.push_back({{"name", attr(c, "name")}, {"unit", attr(c, "unit")}, {"doc", attr(c, "doc")}});
    else if (tag == "outport")
      outports.push_back(
          {{"name", attr(c, "name")}, {"from", attr(c, "from")}, {"unit", attr(c, "unit")}, {"doc", attr(c, "doc")}});
  }
  return {{"blocks", blocks}, {"wires", wires}, {"logs", logs}, {"inports", inports}, {"outports", outports},
          {"parameters", parameters_of(level)}};
}

// The <define>s of one level (and those nested in them), with their ports and
// parameters first, so that node_of can tell a subsystem's x parameter from a position.
void collect_defines(const XMLElement* level, const std::string& file, nlohmann::json& defines) {
  for (const auto* d = level->FirstChildElement("define"); d; d = d->NextSiblingElement("define")) {
    collect_defines(d, file, defines);
    const std::string name = attr(d, "name");
    if (!defines.contains(name)) defines[name] = {{"name", name}, {"doc", attr(d, "doc")}, {"file", file},
                                                  {"parameters", parameters_of(d)}};
  }
}

void fill_levels(const XMLElement* level, nlohmann::json& defines) {
  for (const auto* d = level->FirstChildElement("define"); d; d = d->NextSiblingElement("define")) {
    fill_levels(d, defines);
    nlohmann::json& entry = defines[attr(d, "name")];
    if (entry.contains("blocks")) continue;  // a name defined twice: the loader reports it
    const nlohmann::json inside = level_of(d, defines);
    for (const auto& [key, value] : inside.items()) entry[key] = value;
  }
}

// Follows <include>s depth first; `seen` stops a file included twice (or in a circle).
void read_includes(const XMLElement* level, const fs::path& file, const ServedTree& tree, const LibraryLookup& library,
                   std::set<fs::path>& seen, nlohmann::json& defines) {
  for (const auto* inc = level->FirstChildElement("include"); inc; inc = inc->NextSiblingElement("include")) {
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(file.parent_path() / attr(inc, "file"), ec);
    if (ec || !tree.contains(target) || !seen.insert(target).second || seen.size() > 200) continue;
    const tinyxml2::XMLDocument* lib = library(target);
    if (!lib || !lib->RootElement()) continue;
    read_includes(lib->RootElement(), target, tree, library, seen, defines);
    collect_defines(lib->RootElement(), tree.relative(target), defines);
    fill_levels(lib->RootElement(), defines);
  }
  for (const auto* d = level->FirstChildElement("define"); d; d = d->NextSiblingElement("define"))
    read_includes(d, file, tree, library, seen, defines);
}

}  // namespace

nlohmann::json diagram_view(const tinyxml2::XMLDocument& doc, const fs::path& file, const ServedTree& tree) {
  std::map<fs::path, std::unique_ptr<tinyxml2::XMLDocument>> read;
  return diagram_view(doc, file, tree, [&read](const fs::path& path) -> const tinyxml2::XMLDocument* {
    auto& lib = read[path];
    if (!lib) {
      lib = std::make_unique<tinyxml2::XMLDocument>();
      if (lib->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) lib->Clear();
    }
    return lib.get();
  });
}

nlohmann::json diagram_view(const tinyxml2::XMLDocument& doc, const fs::path& file, const ServedTree& tree,
                            const LibraryLookup& library) {
  const XMLElement* root = doc.RootElement();
  nlohmann::json defines = nlohmann::json::object();
  std::set<fs::path> seen{file};
  read_includes(root, file, tree, library, seen, defines);
  collect_defines(root, tree.relative(file), defines);
  fill_levels(root, defines);
  nlohmann::json simulation = nlohmann::json::object();
  if (const auto* s = root->FirstChildElement("simulation"))
    for (const auto* a = s->FirstAttribute(); a; a = a->Next()) simulation[a->Name()] = a->Value();
  const std::string name = attr(root, "name");
  return {{"name", name.empty() ? file.stem().string() : name},
          {"doc", attr(root, "doc")},
          {"parameters", parameters_of(root)},
          {"top", level_of(root, defines)},
          {"defines", defines},
          {"simulation", simulation}};
}

}  // namespace blocksim::serve
