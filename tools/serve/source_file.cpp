#include "tools/serve/source_file.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace blocksim::serve {

namespace {

// tinyxml2 indents four spaces a level; the diagrams are written with two. A node
// that a blank line preceded in the file gets one again (unless it is now the first
// child of its parent, where the blank would sit inside the parent's tag).
class DiagramPrinter : public tinyxml2::XMLPrinter {
 public:
  explicit DiagramPrinter(const std::set<const tinyxml2::XMLNode*>& blank_before) : blank_before_(blank_before) {}

  bool VisitEnter(const tinyxml2::XMLElement& el, const tinyxml2::XMLAttribute* first) override {
    blank_line(el);
    return XMLPrinter::VisitEnter(el, first);
  }
  bool Visit(const tinyxml2::XMLComment& comment) override {
    blank_line(comment);
    return XMLPrinter::Visit(comment);
  }

 protected:
  void PrintSpace(int depth) override {
    for (int i = 0; i < depth; ++i) Write("  ");
  }

 private:
  void blank_line(const tinyxml2::XMLNode& node) {
    if (node.PreviousSibling() && blank_before_.count(&node)) Write("\n");
  }
  const std::set<const tinyxml2::XMLNode*>& blank_before_;
};

std::vector<bool> blank_lines(const std::string& text) {
  std::vector<bool> blank{false};  // by line number, from 1
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    blank.push_back(line.find_first_not_of(" \t\r") == std::string::npos);
  return blank;
}

void note_blank_lines(const tinyxml2::XMLNode* parent, const std::vector<bool>& blank,
                      std::set<const tinyxml2::XMLNode*>& out) {
  for (const auto* c = parent->FirstChild(); c; c = c->NextSibling()) {
    const int line = c->GetLineNum();
    if (c->PreviousSibling() && line > 1 && line - 1 < static_cast<int>(blank.size()) && blank[line - 1]) out.insert(c);
    note_blank_lines(c, blank, out);
  }
}

}  // namespace

std::string document_text(const tinyxml2::XMLDocument& doc, const std::set<const tinyxml2::XMLNode*>& blank_before) {
  DiagramPrinter printer(blank_before);
  doc.Print(&printer);
  return printer.CStr();
}

std::string SourceFile::text() const { return document_text(doc, blank_before); }

std::unique_ptr<SourceFile> parse_source_text(const std::string& text, const std::filesystem::path& path,
                                              std::string& error) {
  auto file = std::make_unique<SourceFile>();
  file->path = path;
  if (file->doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS || !file->doc.RootElement()) {
    error = file->doc.Error() ? file->doc.ErrorStr() : "no root element";
    return nullptr;
  }
  note_blank_lines(&file->doc, blank_lines(text), file->blank_before);
  file->printed = file->text();
  return file;
}

std::unique_ptr<SourceFile> read_source_file(const std::filesystem::path& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read " + path.string();
    return nullptr;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_source_text(text.str(), path, error);
}

}  // namespace blocksim::serve
