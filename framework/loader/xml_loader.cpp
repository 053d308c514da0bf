#include "framework/loader/xml_loader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cctype>
#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "framework/loader/conditional_attributes.h"
#include "framework/loader/load_limits.h"
#include "framework/near_names.h"
#include "framework/loader/recipe.h"
#include "framework/loader/override_check.h"
#include "framework/model/param_binding.h"
#include "framework/loader/parameter_scope.h"
#include "framework/plugin.h"
#include "framework/registry.h"
#include "framework/text.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!trim(item).empty()) out.push_back(trim(item));
  return out;
}

bool valid_name(const std::string& n) { return is_identifier(n); }

struct Definition {
  std::string name;
  const XMLElement* element;
  std::string file;
  std::vector<std::string> inports, outports;
  std::vector<std::string> inport_units, outport_units;
};

// A signal end before flattening: a real block port, or a subsystem port ("virtual",
// keyed "plant#in.u") that is resolved to the real driver once everything is read.
struct End {
  bool is_virtual = false;
  std::string key;
  PortRef real;
  std::string text;  // as written, for messages
};

// One level of the hierarchy being instantiated: the diagram or a subsystem instance.
struct Level {
  std::string path;  // "" at the top, "plant", "plant/inner"
  std::string label;
  const ParameterScope* scope = nullptr;
  const Definition* definition = nullptr;  // null at the top
  std::set<std::string> blocks;
  std::map<std::string, const Definition*> children;

  std::string prefix() const { return path.empty() ? "" : path + "/"; }
};

class Loader {
 public:
  explicit Loader(const LoadOptions& options)
      : override_list_(options.overrides),
        overrides_origin_(options.overrides_origin),
        override_locations_(options.override_locations),
        file_texts_(options.file_texts) {
    for (const auto& [name, value] : options.overrides) {
      auto slash = name.rfind('/');
      std::string path = slash == std::string::npos ? "" : name.substr(0, slash);
      std::string param = slash == std::string::npos ? name : name.substr(slash + 1);
      overrides_[path][param] = value;
    }
  }

  LoadedDiagram load(const XMLDocument& doc, const std::string& file) {
    const XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Name()) != "diagram")
      throw InputError({file, root ? root->GetLineNum() : 0},
                       "the root element must be <diagram>, got <" +
                           std::string(root ? root->Name() : "nothing") + ">");
    check_attributes(root, file, {"name", "version", "doc"});
    std::string name = root->Attribute("name") ? root->Attribute("name") : fs::path(file).stem().string();
    if (const char* v = root->Attribute("version"); v && std::string(v) != "1")
      throw InputError({file, root->GetLineNum()}, "unsupported diagram version '" + std::string(v) + "' (this blocksim reads version 1)");

    LoadedDiagram out{Diagram(name), {}, {}, file, {}, {}};
    diagram_ = &out.diagram;
    loaded_files_.insert(fs::weakly_canonical(file).string());
    // On the stack too, so a library that includes the diagram back is a cycle.
    include_stack_.push_back(fs::weakly_canonical(file).string());
    collect_definitions(root, file);
    include_stack_.pop_back();

    auto& scope = new_scope("", "diagram '" + name + "'", nullptr);
    define_parameters(root, file, scope, nullptr, nullptr, "");
    apply_overrides("", scope);

    Level top{"", "diagram '" + name + "'", &scope, nullptr, {}, {}};
    instantiate(root, file, top);
    // Only now are all scopes known, for the names an unknown one is near to.
    check_overrides(recipe_, file, override_list_, overrides_origin_, override_locations_);
    resolve_pending();

    const auto& recorded = recipe_.scopes.front().entries;  // the same names, in the same order
    for (const auto& [entry, value] : scope.evaluated()) {
      out.parameters.push_back({entry.name, entry.text, entry.unit, value, "", "", "default", {}});
      for (const auto& r : recorded)
        if (r.name == entry.name) {
          out.parameters.back().doc = r.doc;
          out.parameters.back().origin = r.origin;
          out.parameters.back().set_at = r.set_at;
        }
    }
    read_simulation(root, file, scope, out.simulation);
    out.outline = std::move(outline_);
    out.recipe = std::make_shared<const DiagramRecipe>(std::move(recipe_));
    return out;
  }

 private:
  // Every definition reachable from this element: inline <define>s and included files.
  void collect_definitions(const XMLElement* el, const std::string& file) {
    for (const XMLElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string tag = c->Name();
      if (tag == "include") {
        check_attributes(c, file, {"file"});
        const char* rel = c->Attribute("file");
        if (!rel) throw InputError({file, c->GetLineNum()}, "<include> needs a file attribute");
        include(fs::path(file).parent_path() / rel, {file, c->GetLineNum()});
      } else if (tag == "define") {
        add_definition(c, file);
      } else if (tag == "plugin") {
        load_plugin_element(c, file);
      }
    }
  }

  // <plugin file="libx.so"/>: a block library, relative to the file that names it.
  void load_plugin_element(const XMLElement* el, const std::string& file) {
    check_attributes(el, file, {"file"});
    const SourceLocation where{file, el->GetLineNum()};
    const char* rel = el->Attribute("file");
    if (!rel || !*rel) throw InputError(where, "<plugin> needs a file attribute (a block library, libNAME.so)");
    load_plugin(resolve_plugin_file(rel, fs::path(file).parent_path().string()), where);
  }

  void include(const fs::path& path, const SourceLocation& where) {
    std::string canonical = fs::weakly_canonical(path).string();
    if (auto first = std::find(include_stack_.begin(), include_stack_.end(), canonical);
        first != include_stack_.end()) {
      std::string chain;
      for (auto f = first; f != include_stack_.end(); ++f) chain += *f + " -> ";
      throw InputError(where, "include cycle: " + chain + canonical);
    }
    if (!loaded_files_.insert(canonical).second) return;  // included already: once is enough
    if (include_stack_.size() > static_cast<size_t>(limits::kMaxIncludeDepth))
      throw InputError(where, "includes nested deeper than " + std::to_string(limits::kMaxIncludeDepth) + " files (" +
                                  include_stack_.front() + " -> ... -> " + include_stack_.back() + " -> " + canonical + ")");
    auto doc = std::make_unique<XMLDocument>();
    std::string file = path.lexically_normal().string();
    if (auto text = file_texts_.find(canonical); text != file_texts_.end()) {
      if (doc->Parse(text->second.c_str(), text->second.size()) != tinyxml2::XML_SUCCESS) throw_parse_error(*doc, file);
    } else {
      parse_file(*doc, file, where);
    }
    const XMLElement* root = doc->RootElement();
    if (!root || std::string(root->Name()) != "library")
      throw InputError({file, root ? root->GetLineNum() : 0},
                       "an included file's root element must be <library>");
    check_attributes(root, file, {"name", "doc"});
    include_stack_.push_back(canonical);
    for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string tag = c->Name();
      if (tag != "include" && tag != "define" && tag != "plugin")
        throw InputError({file, c->GetLineNum()}, "unexpected <" + tag + "> in a library (it holds <define>, <include> and <plugin>)");
    }
    collect_definitions(root, file);
    include_stack_.pop_back();
    docs_.push_back(std::move(doc));
  }

  void add_definition(const XMLElement* el, const std::string& file) {
    check_attributes(el, file, {"name", "doc"});
    std::string name = required(el, file, "name");
    if (auto it = definitions_.find(name); it != definitions_.end())
      throw InputError({file, el->GetLineNum()}, "subsystem type '" + name + "' is defined twice (also at " +
                                                     it->second.file + ":" + std::to_string(it->second.element->GetLineNum()) + ")");
    if (Registry::instance().find(name))
      throw InputError({file, el->GetLineNum()}, "subsystem type '" + name + "' has the name of a block type");
    Definition d{name, el, file, {}, {}, {}, {}};
    for (const XMLElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string tag = c->Name();
      if (tag == "inport" || tag == "outport") {
        std::string port = required(c, file, "name");
        if (!valid_name(port)) throw InputError({file, c->GetLineNum()}, "invalid port name '" + port + "'");
        auto& list = tag == "inport" ? d.inports : d.outports;
        if (std::find(list.begin(), list.end(), port) != list.end())
          throw InputError({file, c->GetLineNum()}, "duplicate " + tag + " '" + port + "' in subsystem type '" + name + "'");
        list.push_back(port);
        (tag == "inport" ? d.inport_units : d.outport_units).push_back(c->Attribute("unit") ? c->Attribute("unit") : "");
      }
    }
    collect_definitions(el, file);  // nested <define>s are global too
    definitions_.emplace(name, std::move(d));
  }

  ParameterScope& new_scope(const std::string& path, std::string label, const ParameterScope* parent) {
    recipe_.scopes.push_back({path, label, parent ? scope_index_.at(parent) : -1, {}});
    scopes_.push_back(std::make_unique<ParameterScope>(std::move(label), parent));
    scope_index_[scopes_.back().get()] = static_cast<int>(recipe_.scopes.size()) - 1;
    return *scopes_.back();
  }

  // Defines a parameter and records it for DiagramTemplate.
  void define(ParameterScope& scope, const std::string& name, const std::string& text, const std::string& unit,
              const std::string& doc, const SourceLocation& where, const ParameterScope* eval_scope = nullptr) {
    scope.define(name, text, unit, where, eval_scope);
    recipe_.scopes[scope_index_.at(&scope)].entries.push_back(
        {name, text, unit, where, eval_scope ? scope_index_.at(eval_scope) : -1, doc,
         eval_scope ? "instance" : "default", where});
  }

  // <parameters><param name value unit doc/></parameters>. For a subsystem instance,
  // values given as instance attributes replace the defaults and are evaluated in the
  // enclosing scope.
  void define_parameters(const XMLElement* el, const std::string& file, ParameterScope& scope,
                         const XMLElement* instance, const ParameterScope* enclosing,
                         const std::string& instance_file) {
    std::set<std::string> declared;
    for (const XMLElement* ps = el->FirstChildElement("parameters"); ps;
         ps = ps->NextSiblingElement("parameters")) {
      check_attributes(ps, file, {});
      for (const XMLElement* p = ps->FirstChildElement(); p; p = p->NextSiblingElement()) {
        if (std::string(p->Name()) != "param")
          throw InputError({file, p->GetLineNum()}, "unexpected <" + std::string(p->Name()) + "> in <parameters> (use <param name=\"..\" value=\"..\" unit=\"..\"/>)");
        check_attributes(p, file, {"name", "value", "unit", "doc"});
        std::string name = required(p, file, "name");
        if (!valid_name(name)) throw InputError({file, p->GetLineNum()}, "invalid parameter name '" + name + "'");
        std::string value = required(p, file, "value");
        std::string unit = p->Attribute("unit") ? p->Attribute("unit") : "";
        std::string doc = p->Attribute("doc") ? p->Attribute("doc") : "";
        declared.insert(name);
        if (instance && instance->Attribute(name.c_str()))
          define(scope, name, instance->Attribute(name.c_str()), unit, doc, {instance_file, instance->GetLineNum()},
                 enclosing);
        else
          define(scope, name, value, unit, doc, {file, p->GetLineNum()});
      }
    }
    if (instance) {
      for (const auto* a = instance->FirstAttribute(); a; a = a->Next()) {
        std::string n = a->Name();
        if (n == "type" || n == "name" || declared.count(n) || is_position_attribute(n) || is_conditional_attribute(n))
          continue;
        throw InputError({instance_file, instance->GetLineNum()},
                         "subsystem '" + std::string(instance->Attribute("name") ? instance->Attribute("name") : "?") +
                             "' has no parameter '" + n + "' (parameters: " + join_or(declared, "none") + ")");
      }
    }
  }

  void apply_overrides(const std::string& path, ParameterScope& scope) {
    auto it = overrides_.find(path);
    if (it == overrides_.end()) return;
    for (const auto& [name, value] : it->second) {
      if (!scope.defines(name)) continue;  // an error once every scope is known (load())
      // One written in a parameter file is reported at its line there.
      const auto at = override_locations_.find(path.empty() ? name : path + "/" + name);
      if (at != override_locations_.end()) scope.override_value(name, value, "the parameter file", &at->second);
      else scope.override_value(name, value, overrides_origin_);
      for (auto& entry : recipe_.scopes[scope_index_.at(&scope)].entries)
        if (entry.name == name) {
          entry.text = value;
          entry.eval_scope = -1;
          entry.origin = at != override_locations_.end() ? "the parameter file" : overrides_origin_;
          entry.set_at = at != override_locations_.end() ? at->second : SourceLocation{};
        }
    }
  }

  void instantiate(const XMLElement* body, const std::string& file, Level& level) {
    // First the things that can be named, then the wires between them.
    for (const XMLElement* c = body->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string tag = c->Name();
      if (tag == "block") add_block(c, file, level);
      else if (tag == "subsystem") add_subsystem(c, file, level);
      else if (tag == "inport" || tag == "outport") {
        if (!level.definition) throw InputError({file, c->GetLineNum()}, "<" + tag + "> belongs in a <define>");
        check_attributes(c, file, tag == "inport" ? std::vector<std::string>{"name", "unit", "doc"}
                                                  : std::vector<std::string>{"name", "from", "unit", "doc"});
      } else if (tag == "parameters" || tag == "include" || tag == "define" || tag == "plugin" || tag == "connect" ||
                 tag == "log" || tag == "description") {
      } else if (tag == "simulation") {
        if (level.definition) throw InputError({file, c->GetLineNum()}, "<simulation> belongs at the top of a <diagram>");
      } else {
        throw InputError({file, c->GetLineNum()}, "unknown element <" + tag + "> in " + level.label +
                                                      " (elements: parameters, include, define, block, subsystem, inport, outport, connect, log, simulation)");
      }
    }
    for (const XMLElement* c = body->FirstChildElement(); c; c = c->NextSiblingElement()) {
      std::string tag = c->Name();
      SourceLocation where{file, c->GetLineNum()};
      if (tag == "connect") {
        check_attributes(c, file, {"from", "to"});
        End from = source(level, required(c, file, "from"), where);
        std::vector<std::string> targets = split_list(required(c, file, "to"));
        if (targets.empty()) throw InputError(where, "<connect> needs at least one target in 'to'");
        for (const auto& t : targets) wire(from, sink(level, t, where), where);
      } else if (tag == "subsystem") {
        wire_condition(level, c, where);
      } else if (tag == "outport" && c->Attribute("from")) {
        End from = source(level, c->Attribute("from"), where);
        End port = virtual_end(level.path, "out", c->Attribute("name"));
        if (const char* unit = c->Attribute("unit")) port_units_[port.key] = unit;
        wire(from, port, where);
      } else if (tag == "log") {
        check_attributes(c, file, {"signal", "as", "unit"});
        std::string signal = required(c, file, "signal");
        std::string column = c->Attribute("as") ? c->Attribute("as") : signal;
        pending_logs_.push_back({source(level, signal, where), level.prefix() + column, where,
                                 c->Attribute("unit") ? c->Attribute("unit") : ""});
      }
    }
  }

  void add_block(const XMLElement* el, const std::string& file, Level& level) {
    SourceLocation where{file, el->GetLineNum()};
    std::string type = required(el, file, "type");
    std::string name = required(el, file, "name");
    check_local_name(name, where, level);
    std::string path = level.prefix() + name;
    const BlockType* t = Registry::instance().find(type);
    if (!t) {
      if (definitions_.count(type))
        throw InputError(where, "'" + type + "' is a subsystem type: write <subsystem type=\"" + type + "\" .../>");
      try {
        Registry::instance().get(type);
      } catch (const InputError& e) {
        throw InputError(where, "block '" + path + "': " + e.message());
      }
    }
    if (type == "EnablePort" || type == "TriggerPort")
      throw InputError(where, "block '" + path + "': " + type + " is the " +
                                  (type == "EnablePort" ? "enable" : "trigger") +
                                  " input of a conditional subsystem, placed by the loader: write <subsystem ... " +
                                  (type == "EnablePort" ? "enable" : "trigger") + "=\"SIGNAL\"> (docs/diagrams.md)");
    std::map<std::string, std::string> given;
    for (const auto* a = el->FirstAttribute(); a; a = a->Next()) {
      std::string n = a->Name();
      if (n == "type" || n == "name") continue;
      if (is_position_attribute(n) && !(t && t->schema.find(n))) continue;
      given[n] = a->Value();
    }
    read_position(el, where, path, t ? &t->schema : nullptr, nullptr);
    if (t) resolve_file_paths(t->schema, file, given);
    try {
      diagram_->add_block(path, type, t->create(bind_params(t->schema, given, level.scope->lookup_function())), where);
      recipe_.blocks.push_back({std::move(given), scope_index_.at(level.scope)});
    } catch (const ParamError& e) {
      throw InputError(where, "block '" + path + "' (" + type + "): " + e.what() + level.scope->did_you_mean(e));
    } catch (const InputError& e) {
      if (!e.where().file.empty()) throw;
      throw InputError(where, "block '" + path + "' (" + type + "): " + e.message());
    }
    level.blocks.insert(name);
  }

  // A file parameter (ParamSchema::file_path) is relative to the file it is written in.
  static void resolve_file_paths(const ParamSchema& schema, const std::string& file,
                                 std::map<std::string, std::string>& given) {
    for (auto& [name, text] : given) {
      const ParamSpec* spec = schema.find(name);
      if (spec && spec->file_path && !text.empty() && fs::path(text).is_relative())
        text = (fs::path(file).parent_path() / text).lexically_normal().string();
    }
  }

  void add_subsystem(const XMLElement* el, const std::string& file, Level& level) {
    SourceLocation where{file, el->GetLineNum()};
    std::string type = required(el, file, "type");
    std::string name = required(el, file, "name");
    check_local_name(name, where, level);
    auto it = definitions_.find(type);
    if (it == definitions_.end()) {
      if (Registry::instance().find(type))
        throw InputError(where, "'" + type + "' is a block type: write <block type=\"" + type + "\" .../>");
      std::string list = join_or(definitions_, "none; include its file", [](const auto& entry) { return entry.first; });
      throw InputError(where, "unknown subsystem type '" + type + "' (defined: " + list + ")");
    }
    const Definition& def = it->second;
    if (std::find(instantiating_.begin(), instantiating_.end(), type) != instantiating_.end())
      throw InputError(where, "subsystem type '" + type + "' contains itself");
    std::string path = level.prefix() + name;
    if (instantiating_.size() >= static_cast<size_t>(limits::kMaxSubsystemDepth))
      throw InputError(where, "subsystem '" + path + "' (" + type + ") is nested deeper than " +
                                  std::to_string(limits::kMaxSubsystemDepth) + " levels (" + instantiating_.front() +
                                  " -> ... -> " + instantiating_.back() + " -> " + type + ")");
    auto& scope = new_scope(path, "subsystem '" + path + "' (" + type + ")", level.scope);
    define_parameters(def.element, def.file, scope, el, level.scope, file);
    read_position(el, where, path, nullptr, &scope);
    std::optional<ConditionalAttributes> condition = read_conditional_attributes(el, file, path, *level.scope);
    outline_.subsystems.push_back({path, type, where, def.inports, def.outports, def.inport_units, def.outport_units,
                                   condition ? condition->written : std::vector<std::pair<std::string, std::string>>{}});
    apply_overrides(path, scope);
    instance_where_[path] = where;
    Level child{path, "subsystem '" + path + "' (" + type + ")", &scope, &def, {}, {}};
    if (condition) add_control_block(*condition, scope, child);
    instantiating_.push_back(type);
    instantiate(def.element, def.file, child);
    instantiating_.pop_back();
    if (condition) {
      condition->group.end = static_cast<int>(diagram_->blocks().size());
      diagram_->add_conditional(condition->group);
    }
    level.children[name] = &def;
  }

  // A conditional subsystem's EnablePort or TriggerPort, "ctrl/enable", first of its
  // blocks; the signal is wired to it with the level's connections (wire_condition).
  void add_control_block(ConditionalAttributes& condition, const ParameterScope& scope, Level& child) {
    const BlockType& t = Registry::instance().get(condition.control_type());
    const std::string path = child.prefix() + condition.port();
    condition.group.control = diagram_->add_block(path, t.name, t.create(bind_params(t.schema, {}, scope.lookup_function())),
                                                  condition.group.where);
    recipe_.blocks.push_back({{}, scope_index_.at(&scope)});
    child.blocks.insert(condition.port());  // the name is taken: a block of the definition may not have it
    conditions_[child.path] = condition;
  }

  void wire_condition(const Level& level, const XMLElement* el, const SourceLocation& where) {
    const auto it = conditions_.find(level.prefix() + (el->Attribute("name") ? el->Attribute("name") : ""));
    if (it == conditions_.end()) return;
    const ConditionalAttributes& condition = it->second;
    End from;
    try {
      from = source(level, condition.signal, where);
    } catch (const InputError& e) {
      throw InputError(where, "subsystem '" + condition.group.path + "': " + condition.port() + "=\"" +
                                  condition.signal + "\": " + e.message());
    }
    pending_.push_back({from, PortRef{condition.group.control, 0}, where,
                        PortCrossing{condition.group.path, false, condition.port()}});
  }

  void check_local_name(const std::string& name, const SourceLocation& where, const Level& level) {
    if (!valid_name(name))
      throw InputError(where, "invalid name '" + name + "' (letters, digits and _, not starting with a digit)");
    if (level.blocks.count(name) || level.children.count(name))
      throw InputError(where, "duplicate name '" + level.prefix() + name + "' in " + level.label);
  }

  static End virtual_end(const std::string& instance, const std::string& dir, const std::string& port) {
    End e;
    e.is_virtual = true;
    e.key = instance + "#" + dir + "." + port;
    e.text = (instance.empty() ? "" : instance + ".") + port;
    return e;
  }

  // Resolves a signal source named in this level: a block output, an inport of this
  // subsystem, or an outport of a child subsystem.
  End source(const Level& level, const std::string& text, const SourceLocation& where) {
    return resolve(level, trim(text), where, true);
  }
  End sink(const Level& level, const std::string& text, const SourceLocation& where) {
    return resolve(level, trim(text), where, false);
  }

  End resolve(const Level& level, const std::string& text, const SourceLocation& where, bool is_source) {
    auto dot = text.rfind('.');
    std::string name = dot == std::string::npos ? text : text.substr(0, dot);
    std::string port = dot == std::string::npos ? "" : text.substr(dot + 1);
    const Definition* def = level.definition;
    if (def && port.empty()) {
      const auto& own = is_source ? def->inports : def->outports;
      if (std::find(own.begin(), own.end(), name) != own.end()) {
        End e = virtual_end(level.path, is_source ? "in" : "out", name);
        e.text = level.path + "." + name;
        return e;
      }
    }
    if (auto c = level.children.find(name); c != level.children.end()) {
      const auto& ports = is_source ? c->second->outports : c->second->inports;
      const char* kind = is_source ? "output" : "input";
      const std::string list = join_or(ports, "none");
      if (port.empty()) {
        if (ports.size() != 1)
          throw InputError(where, "subsystem '" + level.prefix() + name + "' has " + std::to_string(ports.size()) + " " + kind +
                                      "s; name one as '" + name + ".PORT' (" + kind + "s: " + list + ")");
        port = ports[0];
      }
      if (std::find(ports.begin(), ports.end(), port) == ports.end())
        throw InputError(where, "subsystem '" + level.prefix() + name + "' (" + c->second->name + ") has no " + kind + " '" +
                                    port + "' (" + kind + "s: " + list + ")");
      return virtual_end(level.prefix() + name, is_source ? "out" : "in", port);
    }
    if (level.blocks.count(name)) {
      End e;
      e.text = level.prefix() + text;
      e.real = is_source ? diagram_->output(e.text, where) : diagram_->input(e.text, where);
      return e;
    }
    std::string hint;
    if (def) {
      const auto& own = is_source ? def->inports : def->outports;
      if (!own.empty()) {
        hint = " (this subsystem's " + std::string(is_source ? "inports" : "outports") + ": " + join(own) + ")";
      }
    }
    throw InputError(where, "no block, subsystem or port named '" + name + "' in " + level.label +
                                near_names_in(level, name, is_source) + hint);
  }

  // "; did you mean 'lag'?" from the names a signal end can take in this level: its
  // blocks, its subsystems and (inside a subsystem) its own ports.
  static std::string near_names_in(const Level& level, const std::string& name, bool is_source) {
    std::vector<std::string> names(level.blocks.begin(), level.blocks.end());
    for (const auto& [child, definition] : level.children) names.push_back(child);
    if (level.definition) {
      const auto& own = is_source ? level.definition->inports : level.definition->outports;
      names.insert(names.end(), own.begin(), own.end());
    }
    const std::vector<std::string> near = near_names(name, names);
    return near.empty() ? "" : "; did you mean " + quoted_list(near) + "?";
  }

  void wire(const End& from, const End& to, const SourceLocation& where) {
    if (!to.is_virtual) {
      pending_.push_back({from, to.real, where, std::nullopt});
      return;
    }
    if (auto it = drivers_.find(to.key); it != drivers_.end())
      throw InputError(where, "'" + to.text + "' is connected twice (first at line " +
                                  std::to_string(it->second.second.line) + ")");
    drivers_[to.key] = {from, where};
  }

  // Follows subsystem ports back to the block output that drives them; `unit` gets
  // the unit declared on the outermost subsystem outport passed, if any.
  PortRef trace(End e, const SourceLocation& where, std::string* unit = nullptr,
                std::vector<PortCrossing>* via = nullptr) {
    for (int depth = 0; e.is_virtual; ++depth) {
      if (via) via->insert(via->begin(), crossing_of(e.key));
      if (auto u = port_units_.find(e.key); unit && unit->empty() && u != port_units_.end()) *unit = u->second;
      auto it = drivers_.find(e.key);
      if (it == drivers_.end()) {
        bool is_input = e.key.find("#in.") != std::string::npos;
        std::string instance = e.key.substr(0, e.key.find('#'));
        SourceLocation at = is_input && instance_where_.count(instance) ? instance_where_[instance] : where;
        throw InputError(at, std::string("subsystem ") + (is_input ? "input" : "output") + " '" + e.text +
                                 "' is not connected" + (is_input ? "" : " inside its definition"));
      }
      if (depth > 10000) throw InputError(where, "subsystem ports are wired in a circle at '" + e.text + "'");
      e = it->second.first;
    }
    return e.real;
  }

  void resolve_pending() {
    for (const auto& p : pending_) {
      std::vector<PortCrossing> via;
      diagram_->connect(trace(p.from, p.where, nullptr, &via), p.to, p.where);
      if (p.into) via.push_back(*p.into);
      outline_.connection_via.push_back(std::move(via));
    }
    for (const auto& l : pending_logs_) {
      std::string unit = l.unit;
      PortRef signal = trace(l.signal, l.where, &unit);
      diagram_->log(signal, l.column, l.where, unit);
    }
    if (pending_logs_.empty()) {
      // Nothing asked for: log every output, as a scope on every line would.
      const auto& blocks = diagram_->blocks();
      for (size_t b = 0; b < blocks.size(); ++b)
        for (size_t p = 0; p < blocks[b].block->outputs_decl().size(); ++p) {
          PortRef ref{static_cast<int>(b), static_cast<int>(p)};
          diagram_->log(ref, diagram_->output_name(ref), blocks[b].where);
        }
    }
  }

  void read_simulation(const XMLElement* root, const std::string& file, const ParameterScope& scope,
                       SimulationOptions& sim) {
    const XMLElement* s = root->FirstChildElement("simulation");
    if (!s) return;
    if (s->NextSiblingElement("simulation"))
      throw InputError({file, s->NextSiblingElement("simulation")->GetLineNum()}, "more than one <simulation>");
    check_attributes(s, file, {"t_start", "t_end", "solver", "rtol", "atol", "output_interval", "output_times",
                               "max_step", "fixed_step", "max_steps", "linear_solver", "jacobian"});
    recipe_.simulation_where = {file, s->GetLineNum()};
    for (const auto* a = s->FirstAttribute(); a; a = a->Next()) recipe_.simulation.emplace_back(a->Name(), a->Value());
    apply_simulation_attributes(recipe_, scope, sim);
  }

  // x and y on <block> and <subsystem> are layout positions (DiagramOutline), unless
  // the block type or the subsystem declares a parameter of that name, which keeps it.
  static bool is_position_attribute(const std::string& name) { return name == "x" || name == "y"; }

  void read_position(const XMLElement* el, const SourceLocation& where, const std::string& path,
                     const ParamSchema* schema, const ParameterScope* scope) {
    double xy[2] = {0, 0};
    int found = 0;
    for (int k = 0; k < 2; ++k) {
      const char* name = k == 0 ? "x" : "y";
      const char* text = el->Attribute(name);
      if (!text || (schema && schema->find(name)) || (scope && scope->defines(name))) continue;
      char* end = nullptr;
      xy[k] = std::strtod(text, &end);
      if (end == text || *end != '\0' || !std::isfinite(xy[k]))
        throw InputError(where, "'" + path + "': layout position " + name + "=\"" + text + "\" is not a finite number");
      ++found;
    }
    if (found == 1) throw InputError(where, "'" + path + "': a layout position needs both x and y");
    if (found == 2) outline_.positions[path] = {xy[0], xy[1]};
  }

  // "plant#out.x" (virtual_end's key) as a crossing.
  static PortCrossing crossing_of(const std::string& key) {
    const auto hash = key.find('#'), dot = key.find('.', hash);
    return {key.substr(0, hash), key.compare(hash + 1, 3, "out") == 0, key.substr(dot + 1)};
  }

  static void check_attributes(const XMLElement* el, const std::string& file, const std::vector<std::string>& allowed) {
    for (const auto* a = el->FirstAttribute(); a; a = a->Next())
      if (std::find(allowed.begin(), allowed.end(), a->Name()) == allowed.end()) {
        throw InputError({file, el->GetLineNum()}, "unknown attribute '" + std::string(a->Name()) + "' on <" + el->Name() +
                                                       "> (allowed: " + join_or(allowed, "none") + ")");
      }
  }

  static std::string required(const XMLElement* el, const std::string& file, const char* attr) {
    const char* v = el->Attribute(attr);
    if (!v || trim(v).empty())
      throw InputError({file, el->GetLineNum()}, "<" + std::string(el->Name()) + "> needs a '" + attr + "' attribute");
    return v;
  }

 public:
  static void parse_file(XMLDocument& doc, const std::string& file, const SourceLocation& where) {
    if (!fs::exists(file)) throw InputError(where, "cannot open '" + file + "': no such file");
    // A FIFO or a device would block the read forever, or never end.
    if (!fs::is_regular_file(file)) throw InputError(where, "cannot read '" + file + "': not a regular file");
    if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) throw_parse_error(doc, file);
  }
  // tinyxml2 says "Error=XML_ERROR_MISMATCHED_ELEMENT ErrorID=14 (0xe) Line number=2:
  // XMLElement name=block"; the location already has the line, so keep
  // "mismatched element (XMLElement name=block)".
  static void throw_parse_error(const XMLDocument& doc, const std::string& file) {
    std::string what = doc.ErrorName() ? doc.ErrorName() : "XML_ERROR";
    if (what.rfind("XML_ERROR_", 0) == 0) what = what.substr(10);
    else if (what.rfind("XML_", 0) == 0) what = what.substr(4);
    for (char& c : what) c = c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
    if (auto at = full.find("Line number="); at != std::string::npos) {
      if (auto colon = full.find(": ", at); colon != std::string::npos && colon + 2 < full.size())
        what += " (" + full.substr(colon + 2) + ")";
    }
    throw InputError({file, doc.ErrorLineNum()}, "malformed XML: " + what);
  }

 private:
  struct PendingWire {
    End from;
    PortRef to;
    SourceLocation where;
    std::optional<PortCrossing> into;  // a conditional subsystem's enable or trigger port
  };
  struct PendingLog {
    End signal;
    std::string column;
    SourceLocation where;
    std::string unit;
  };

  Diagram* diagram_ = nullptr;
  std::map<std::string, std::map<std::string, std::string>> overrides_;
  std::vector<std::pair<std::string, std::string>> override_list_;  // as given, for check_overrides
  std::string overrides_origin_;
  std::map<std::string, SourceLocation> override_locations_;
  std::map<std::string, std::string> file_texts_;
  std::vector<std::unique_ptr<XMLDocument>> docs_;
  std::map<std::string, Definition> definitions_;
  std::vector<std::string> include_stack_;
  std::set<std::string> loaded_files_;
  std::vector<std::string> instantiating_;
  std::list<std::unique_ptr<ParameterScope>> scopes_;
  std::map<const ParameterScope*, int> scope_index_;  // into recipe_.scopes
  DiagramRecipe recipe_;
  DiagramOutline outline_;
  std::map<std::string, std::pair<End, SourceLocation>> drivers_;
  std::map<std::string, SourceLocation> instance_where_;
  std::map<std::string, std::string> port_units_;  // subsystem outport key -> declared unit
  std::vector<PendingWire> pending_;
  std::map<std::string, ConditionalAttributes> conditions_;  // by instance path
  std::vector<PendingLog> pending_logs_;
};

}  // namespace

LoadedDiagram load_diagram(const std::string& path, const LoadOptions& options) {
  XMLDocument doc;
  Loader::parse_file(doc, path, {});
  return Loader(options).load(doc, path);
}

LoadedDiagram load_diagram_text(const std::string& xml, const std::string& path, const LoadOptions& options) {
  XMLDocument doc;
  if (doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS) Loader::throw_parse_error(doc, path);
  return Loader(options).load(doc, path);
}

}  // namespace blocksim
