#include "tools/serve/edit_session.h"

#include "framework/error.h"
#include "framework/registry.h"
#include "tools/serve/diagram_edits.h"
#include "tools/serve/edit_helpers.h"

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace blocksim::serve {

namespace {

constexpr size_t kMaxLibraries = 200;  // a guard against include fans; the shipped diagrams include two

XMLElement* define_under(XMLElement* level, const std::string& name) {
  for (auto* d = level->FirstChildElement("define"); d; d = d->NextSiblingElement("define")) {
    if (const char* n = d->Attribute("name"); n && name == n) return d;
    if (auto* inner = define_under(d, name)) return inner;
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<EditSession> EditSession::open(const fs::path& diagram, const ServedTree& tree, std::string& error) {
  auto session = std::unique_ptr<EditSession>(new EditSession());
  session->diagram_ = read_source_file(diagram, error);
  if (!session->diagram_) return nullptr;
  const XMLElement* root = session->diagram_->doc.RootElement();
  if (std::string(root->Name()) != "diagram") {
    error = "its root is not <diagram>";
    return nullptr;
  }
  session->read_includes(root, diagram, tree);
  return session;
}

// Depth first, as the loader reads them; a file included twice is read once.
void EditSession::read_includes(const XMLElement* level, const fs::path& file, const ServedTree& tree) {
  for (const auto* inc = level->FirstChildElement("include"); inc; inc = inc->NextSiblingElement("include")) {
    std::error_code ec;
    const char* rel = inc->Attribute("file");
    if (!rel) continue;
    const fs::path target = fs::weakly_canonical(file.parent_path() / rel, ec);
    if (ec || !tree.contains(target) || target == diagram_->path || libraries_.count(target) ||
        libraries_.size() >= kMaxLibraries || !fs::is_regular_file(target))
      continue;
    std::string ignored;  // a library that does not parse: the loader says why
    auto lib = read_source_file(target, ignored);
    if (!lib) continue;
    const XMLElement* root = lib->doc.RootElement();
    libraries_[target] = std::move(lib);
    read_includes(root, target, tree);
  }
  for (const auto* d = level->FirstChildElement("define"); d; d = d->NextSiblingElement("define"))
    read_includes(d, file, tree);
}

const tinyxml2::XMLDocument* EditSession::library(const fs::path& canonical) const {
  auto it = libraries_.find(canonical);
  return it == libraries_.end() ? nullptr : &it->second->doc;
}

std::vector<const SourceFile*> EditSession::changed_libraries() const {
  std::vector<const SourceFile*> out;
  for (const auto& [path, lib] : libraries_)
    if (lib->text() != lib->printed) out.push_back(lib.get());
  return out;
}

std::map<std::string, std::string> EditSession::changed_texts() const {
  std::map<std::string, std::string> out;
  for (const SourceFile* lib : changed_libraries()) out[lib->path.string()] = lib->text();
  return out;
}

XMLElement* EditSession::find_define(const std::string& name) {
  if (auto* d = define_under(diagram_->doc.RootElement(), name)) return d;
  for (auto& [path, lib] : libraries_)
    if (auto* d = define_under(lib->doc.RootElement(), name)) return d;
  return nullptr;
}

XMLElement* EditSession::new_define(const std::string& name) {
  if (!valid_attribute_name(name)) throw InputError("edits: '" + name + "' is no subsystem type name");
  if (Registry::instance().find(name)) throw InputError("edits: subsystem type '" + name + "' has the name of a block type");
  XMLElement* root = diagram_->doc.RootElement();
  XMLElement* d = diagram_->doc.NewElement("define");
  d->SetAttribute("name", name.c_str());
  insert_after_last(root, d, {"define"}, {"include", "parameters"});
  return d;
}

void EditSession::edit_define(const nlohmann::json& edit) {
  const std::string name = text_of(edit, "name", "define");
  XMLElement* d = find_define(name);
  if (!d) d = new_define(name);
  if (edit.contains("rename")) {
    const std::string to = text_of(edit, "rename", "define " + name);
    if (to != name) {
      if (!valid_attribute_name(to)) throw InputError("edits: define " + name + ": '" + to + "' is no subsystem type name");
      d->SetAttribute("name", to.c_str());
    }
  }
  if (edit.contains("doc")) {
    const std::string doc = text_of(edit, "doc", "define " + name);
    if (doc.empty()) d->DeleteAttribute("doc");
    else if (!d->Attribute("doc") || doc != d->Attribute("doc")) d->SetAttribute("doc", doc.c_str());
  }
  nlohmann::json inside = edit;
  for (const char* key : {"name", "rename", "doc", "file"}) inside.erase(key);
  edit_level(d, inside);
}

void EditSession::apply(const nlohmann::json& edits) {
  if (!edits.is_object()) throw InputError("edits: must be an object");
  nlohmann::json top = edits;
  top.erase("defines");
  if (edits.contains("defines")) {
    if (!edits["defines"].is_array()) throw InputError("edits: 'defines' must be a list");
    for (const auto& d : edits["defines"]) edit_define(d);
  }
  apply_edits(diagram_->doc, top);
}

}  // namespace blocksim::serve
