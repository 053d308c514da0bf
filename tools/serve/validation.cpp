#include "tools/serve/validation.h"

#include <tinyxml2.h>

#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>

#include "framework/error.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"
#include "framework/text.h"

namespace blocksim::serve {

namespace {

// The identifier right after the first `prefix` in `message` ("parameter 'gain'" gives
// "gain"), followed by `end` when one is given; nothing otherwise. Not std::regex: its
// recursion per character overflows the stack on a long name in a message.
std::optional<std::string> name_after(const std::string& message, const std::string& prefix, char end = '\0') {
  const size_t at = message.find(prefix);
  if (at == std::string::npos) return std::nullopt;
  size_t from = at + prefix.size(), to = from;
  while (to < message.size() && (std::isalnum(static_cast<unsigned char>(message[to])) || message[to] == '_')) ++to;
  const std::string name = message.substr(from, to - from);
  if (!is_identifier(name) || (end && (to == message.size() || message[to] != end))) return std::nullopt;
  return name;
}

const tinyxml2::XMLElement* element_at(const tinyxml2::XMLElement* level, int line) {
  for (const auto* c = level->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (c->GetLineNum() == line) return c;
    if (const auto* inner = element_at(c, line)) return inner;
  }
  return nullptr;
}

// The text the error's file has as it will be saved: the diagram's, an edited
// library's, or the file's on the disk.
std::string text_named(const std::string& named, const std::string& xml, const std::string& file,
                       const std::map<std::string, std::string>& file_texts) {
  if (named == file) return xml;
  std::error_code ec;
  const std::string canonical = std::filesystem::weakly_canonical(named, ec).string();
  if (auto it = file_texts.find(canonical); !ec && it != file_texts.end()) return it->second;
  std::ifstream in(named, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return text.str();
}

nlohmann::json located_error(const InputError& e, const std::string& xml, const std::string& file,
                             const std::map<std::string, std::string>& file_texts) {
  nlohmann::json error{{"message", e.what()}, {"line", e.where().line}, {"file", e.where().file}};
  tinyxml2::XMLDocument doc;
  const std::string text = e.where().line > 0 ? text_named(e.where().file, xml, file, file_texts) : "";
  if (!text.empty() && doc.Parse(text.c_str(), text.size()) == tinyxml2::XML_SUCCESS)
    if (const auto* el = doc.RootElement() ? element_at(doc.RootElement(), e.where().line) : nullptr) {
      error["element"] = el->Name();
      if (el->Attribute("name")) error["name"] = el->Attribute("name");
      // The subsystem type it lies in, so the editor shows it at the block inside.
      for (const auto* up = el->Parent() ? el->Parent()->ToElement() : nullptr; up;
           up = up->Parent() ? up->Parent()->ToElement() : nullptr)
        if (std::string(up->Name()) == "define" && up->Attribute("name")) {
          error["define"] = up->Attribute("name");
          break;
        }
    }
  if (auto name = name_after(e.message(), "parameter '", '\'')) error["param"] = *name;
  else if (auto setting = name_after(e.message(), "<simulation> ")) error["param"] = *setting;
  return error;
}

}  // namespace

nlohmann::json validate_text(const std::string& xml, const std::filesystem::path& file,
                             const std::map<std::string, std::string>& file_texts) {
  try {
    LoadOptions options;
    options.file_texts = file_texts;
    LoadedDiagram loaded = load_diagram_text(xml, file.string(), options);
    compile(std::move(loaded.diagram));
    return {{"ok", true}, {"errors", nlohmann::json::array()}};
  } catch (const InputError& e) {
    return {{"ok", false}, {"errors", {located_error(e, xml, file.string(), file_texts)}}};
  } catch (const std::exception& e) {
    return {{"ok", false}, {"errors", {{{"message", e.what()}, {"line", 0}, {"file", file.string()}}}}};
  }
}

}  // namespace blocksim::serve
