#include "framework/io/parameter_file.h"

#include <tinyxml2.h>

#include <charconv>
#include <filesystem>
#include <set>

#include "framework/io/output_files.h"
#include "framework/text.h"

namespace blocksim {

namespace {

using tinyxml2::XMLElement;

void check_attributes(const XMLElement* el, const std::string& file, const std::set<std::string>& allowed) {
  for (const auto* a = el->FirstAttribute(); a; a = a->Next())
    if (!allowed.count(a->Name())) {
      throw InputError({file, el->GetLineNum()}, "unknown attribute '" + std::string(a->Name()) + "' on <" +
                                                     el->Name() + "> (allowed: " + join(allowed) + ")");
    }
}

StateValue read_state(const XMLElement* c, const std::string& path) {
  check_attributes(c, path, {"name", "value", "unit"});
  const SourceLocation where{path, c->GetLineNum()};
  const char* name = c->Attribute("name");
  if (!name || !*name) throw InputError(where, "<state> needs a 'name' attribute");
  double value = 0;
  if (c->QueryDoubleAttribute("value", &value) != tinyxml2::XML_SUCCESS)
    throw InputError(where, "<state name=\"" + std::string(name) + "\"> needs a numeric 'value' attribute");
  return {name, value, where};
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ParameterFile::overrides() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : entries) out.emplace_back(e.name, e.value);
  return out;
}

std::map<std::string, SourceLocation> ParameterFile::override_locations() const {
  std::map<std::string, SourceLocation> out;
  for (const auto& e : entries) out[e.name] = {path, e.line};
  return out;
}

ParameterFile read_parameter_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError("cannot open parameter file '" + path + "': no such file");
  if (!std::filesystem::is_regular_file(path))  // a FIFO would block the read forever
    throw InputError("cannot read parameter file '" + path + "': not a regular file");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError({path, doc.ErrorLineNum()},
                     std::string("malformed XML in parameter file: ") + (doc.ErrorName() ? doc.ErrorName() : "?"));
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "parameters")
    throw InputError({path, root ? root->GetLineNum() : 0},
                     "a parameter file's root element must be <parameters>, got <" +
                         std::string(root ? root->Name() : "nothing") + ">");
  check_attributes(root, path, {"diagram", "doc"});
  ParameterFile f;
  f.path = path;
  if (const char* d = root->Attribute("diagram")) f.diagram = d;
  if (const char* d = root->Attribute("doc")) f.doc = d;
  std::set<std::string> seen;
  for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
    std::string tag = c->Name();
    if (tag == "tuning" || tag == "operating_point") {
      auto& into = tag == "tuning" ? f.tuning : f.operating_point;
      for (const auto* a = c->FirstAttribute(); a; a = a->Next()) into.emplace_back(a->Name(), a->Value());
      continue;
    }
    if (tag == "state") {
      f.states.push_back(read_state(c, path));
      continue;
    }
    if (tag != "param")
      throw InputError({path, c->GetLineNum()}, "unexpected <" + tag + "> in <parameters> (use <param name=\"..\" value=\"..\"/>)");
    check_attributes(c, path, {"name", "value", "unit", "doc"});
    const char* name = c->Attribute("name");
    const char* value = c->Attribute("value");
    if (!name || !*name) throw InputError({path, c->GetLineNum()}, "<param> needs a 'name' attribute");
    if (!value || !*value) throw InputError({path, c->GetLineNum()}, "<param name=\"" + std::string(name) + "\"> needs a 'value' attribute");
    if (!seen.insert(name).second)
      throw InputError({path, c->GetLineNum()}, "parameter '" + std::string(name) + "' is given twice");
    f.entries.push_back({name, value, c->Attribute("unit") ? c->Attribute("unit") : "",
                         c->Attribute("doc") ? c->Attribute("doc") : "", c->GetLineNum()});
  }
  return f;
}

void write_parameter_file(const std::string& path, const ParameterFile& f) {
  AtomicFile out(path);
  write_parameter_file(out.stream(), f);
  out.commit();
}

void write_parameter_file(std::ostream& out, const ParameterFile& f) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  XMLElement* root = doc.NewElement("parameters");
  if (!f.diagram.empty()) root->SetAttribute("diagram", f.diagram.c_str());
  if (!f.doc.empty()) root->SetAttribute("doc", f.doc.c_str());
  doc.InsertEndChild(root);
  for (const auto& e : f.entries) {
    XMLElement* p = doc.NewElement("param");
    p->SetAttribute("name", e.name.c_str());
    p->SetAttribute("value", e.value.c_str());
    if (!e.unit.empty()) p->SetAttribute("unit", e.unit.c_str());
    if (!e.doc.empty()) p->SetAttribute("doc", e.doc.c_str());
    root->InsertEndChild(p);
  }
  if (!f.tuning.empty()) {
    XMLElement* t = doc.NewElement("tuning");
    for (const auto& [k, v] : f.tuning) t->SetAttribute(k.c_str(), v.c_str());
    root->InsertEndChild(t);
  }
  for (size_t i = 0; i < f.states.size(); ++i) {
    XMLElement* e = doc.NewElement("state");
    e->SetAttribute("name", f.states[i].name.c_str());
    e->SetAttribute("value", format_number(f.states[i].value).c_str());
    if (i < f.state_units.size() && !f.state_units[i].empty()) e->SetAttribute("unit", f.state_units[i].c_str());
    root->InsertEndChild(e);
  }
  if (!f.operating_point.empty()) {
    XMLElement* t = doc.NewElement("operating_point");
    for (const auto& [k, v] : f.operating_point) t->SetAttribute(k.c_str(), v.c_str());
    root->InsertEndChild(t);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out << printer.CStr();
}

std::string format_number(double v) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(v);
}

}  // namespace blocksim
