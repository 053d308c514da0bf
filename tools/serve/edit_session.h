// The files one editor request reads and changes: the diagram, and the libraries it
// includes that lie in the served folder (a subsystem type is defined in one of
// them, and editing its inside edits that file, for every diagram that includes it).
//
// The edits (diagram_edits.h) are the diagram's top level, plus
//
//   "defines": [{"name": TYPE as the file names it, "rename": NEW (optional), "doc",
//                "parameters", "blocks", "wires", "inports", "outports"}]
//
// each applied in place to the <define name=TYPE> wherever it is (a type no file
// defines yet is a new <define> in the diagram, after its includes and defines).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/serve/served_tree.h"
#include "tools/serve/source_file.h"

namespace blocksim::serve {

class EditSession {
 public:
  // nullptr, with `error` set, when the diagram does not parse or its root is no <diagram>.
  static std::unique_ptr<EditSession> open(const std::filesystem::path& diagram, const ServedTree& tree,
                                           std::string& error);

  // InputError naming the field for malformed edits.
  void apply(const nlohmann::json& edits);

  const SourceFile& diagram() const { return *diagram_; }
  // The included library at `canonical`, parsed; nullptr when it is not one of them.
  const tinyxml2::XMLDocument* library(const std::filesystem::path& canonical) const;
  // The libraries whose text the edits changed.
  std::vector<const SourceFile*> changed_libraries() const;
  // Those texts by canonical path, as LoadOptions::file_texts takes them.
  std::map<std::string, std::string> changed_texts() const;

 private:
  void read_includes(const tinyxml2::XMLElement* level, const std::filesystem::path& file, const ServedTree& tree);
  tinyxml2::XMLElement* find_define(const std::string& name);
  tinyxml2::XMLElement* new_define(const std::string& name);
  void edit_define(const nlohmann::json& edit);

  std::unique_ptr<SourceFile> diagram_;
  std::map<std::filesystem::path, std::unique_ptr<SourceFile>> libraries_;
};

}  // namespace blocksim::serve
