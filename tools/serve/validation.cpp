#include "tools/serve/validation.h"

#include <tinyxml2.h>

#include <regex>

#include "framework/error.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"

namespace blocksim::serve {

namespace {

const tinyxml2::XMLElement* element_at(const tinyxml2::XMLElement* level, int line) {
  for (const auto* c = level->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (c->GetLineNum() == line) return c;
    if (const auto* inner = element_at(c, line)) return inner;
  }
  return nullptr;
}

nlohmann::json located_error(const InputError& e, const std::string& xml, const std::string& file) {
  nlohmann::json error{{"message", e.what()}, {"line", e.where().line}, {"file", e.where().file}};
  tinyxml2::XMLDocument doc;
  if (e.where().file == file && e.where().line > 0 && doc.Parse(xml.c_str(), xml.size()) == tinyxml2::XML_SUCCESS)
    if (const auto* el = doc.RootElement() ? element_at(doc.RootElement(), e.where().line) : nullptr) {
      error["element"] = el->Name();
      if (el->Attribute("name")) error["name"] = el->Attribute("name");
    }
  static const std::regex parameter(R"(parameter '([A-Za-z_][A-Za-z0-9_]*)')");
  std::smatch m;
  if (std::regex_search(e.message(), m, parameter)) error["param"] = m[1].str();
  return error;
}

}  // namespace

nlohmann::json validate_text(const std::string& xml, const std::filesystem::path& file) {
  try {
    LoadedDiagram loaded = load_diagram_text(xml, file.string());
    compile(std::move(loaded.diagram));
    return {{"ok", true}, {"errors", nlohmann::json::array()}};
  } catch (const InputError& e) {
    return {{"ok", false}, {"errors", {located_error(e, xml, file.string())}}};
  } catch (const std::exception& e) {
    return {{"ok", false}, {"errors", {{{"message", e.what()}, {"line", 0}, {"file", file.string()}}}}};
  }
}

}  // namespace blocksim::serve
