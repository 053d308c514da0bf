// One XML file the editor changes: read with the blank lines that separate its
// elements noted (tinyxml2 drops them), edited in place as a DOM, and printed back
// two spaces a level, as the shipped diagrams are written, with those blank lines
// where they were (before the elements and comments that are still there).
#pragma once

#include <tinyxml2.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace blocksim::serve {

struct SourceFile {
  std::filesystem::path path;  // canonical
  tinyxml2::XMLDocument doc;
  std::set<const tinyxml2::XMLNode*> blank_before;  // nodes a blank line preceded
  std::string printed;  // text() as read, before any edit: a file whose text() still equals it is unchanged

  // The text as it would be saved now.
  std::string text() const;
};

// The file parsed; nullptr (with `error` set) when it is no XML.
std::unique_ptr<SourceFile> read_source_file(const std::filesystem::path& path, std::string& error);
// The same from a text (`path` names it).
std::unique_ptr<SourceFile> parse_source_text(const std::string& text, const std::filesystem::path& path,
                                              std::string& error);

// `doc` printed two spaces a level, a blank line before the nodes in `blank_before`.
std::string document_text(const tinyxml2::XMLDocument& doc, const std::set<const tinyxml2::XMLNode*>& blank_before = {});

}  // namespace blocksim::serve
