#include "framework/model/diagram.h"

#include <algorithm>

#include "framework/model/param_binding.h"
#include "framework/registry.h"
#include "framework/text.h"

namespace blocksim {

int Diagram::add_block(std::string path, std::string type, std::unique_ptr<Block> block,
                       SourceLocation where) {
  if (auto it = index_.find(path); it != index_.end()) {
    const SourceLocation& first = blocks_[it->second].where;
    throw InputError(where, "duplicate block name '" + path + "'" +
                                (first.line > 0 ? " (first defined at line " +
                                                      std::to_string(first.line) + ")"
                                                : ""));
  }
  index_[path] = static_cast<int>(blocks_.size());
  blocks_.push_back({std::move(path), std::move(type), std::move(block), std::move(where)});
  return static_cast<int>(blocks_.size()) - 1;
}

int Diagram::add(const std::string& type, const std::string& path,
                 const std::map<std::string, std::string>& params, SourceLocation where) {
  const BlockType* t = Registry::instance().find(type);
  if (!t) Registry::instance().get(type);  // throws the helpful message
  try {
    return add_block(path, type, t->create(bind_params(t->schema, params, NameLookup{})), where);
  } catch (const ParamError& e) {
    throw InputError(where, "block '" + path + "' (" + type + "): " + e.what());
  }
}

void Diagram::add_conditional(ConditionalGroup group) {
  const int n = static_cast<int>(blocks_.size());
  if (group.control < 0 || group.control >= n || group.end <= group.control || group.end > n)
    throw InputError(group.where, describe(group) + ": its blocks are not in the diagram");
  auto at = std::upper_bound(conditionals_.begin(), conditionals_.end(), group.control,
                             [](int control, const ConditionalGroup& g) { return control < g.control; });
  conditionals_.insert(at, std::move(group));
}

int Diagram::find_block(const std::string& path) const {
  auto it = index_.find(path);
  return it == index_.end() ? -1 : it->second;
}

PortRef Diagram::port(const std::string& spec, const SourceLocation& where, bool is_output) const {
  const char* kind = is_output ? "output" : "input";
  auto dot = spec.rfind('.');
  std::string path = dot == std::string::npos ? spec : spec.substr(0, dot);
  int b = find_block(path);
  if (b < 0) throw InputError(where, "no block named '" + path + "' (in '" + spec + "')");
  const Block& block = *blocks_[b].block;
  const size_t count = is_output ? block.outputs_decl().size() : block.inputs().size();
  // The port list only for the messages: building it for every connection was a
  // good part of loading a large diagram.
  auto list = [&] {
    std::vector<std::string> names;
    for (size_t i = 0; i < count; ++i) names.push_back(is_output ? block.outputs_decl()[i].name : block.inputs()[i].name);
    return join_or(names, "none");
  };
  if (dot == std::string::npos) {
    if (count == 1) return {b, 0};
    throw InputError(where, "block '" + path + "' has " + std::to_string(count) + " " +
                                kind + " ports; name one as '" + path + ".PORT' (" + kind +
                                "s: " + list() + ")");
  }
  std::string name = spec.substr(dot + 1);
  int p = is_output ? block.find_output(name) : block.find_input(name);
  if (p < 0)
    throw InputError(where, "block '" + path + "' (" + blocks_[b].type + ") has no " + kind + " port '" + name +
                                "' (" + kind + "s: " + list() + port_count_note(blocks_[b].type, std::string(kind) + "s") +
                                ")");
  return {b, p};
}

PortRef Diagram::output(const std::string& spec, const SourceLocation& where) const {
  return port(spec, where, true);
}

PortRef Diagram::input(const std::string& spec, const SourceLocation& where) const {
  return port(spec, where, false);
}

void Diagram::connect(PortRef from, PortRef to, SourceLocation where) {
  connections_.push_back({from, to, std::move(where)});
}

void Diagram::connect(const std::string& from, const std::string& to, SourceLocation where) {
  connect(output(from, where), input(to, where), where);
}

void Diagram::log(const std::string& signal, std::string column, SourceLocation where) {
  PortRef p = output(signal, where);
  log(p, column.empty() ? signal : std::move(column), std::move(where));
}

void Diagram::log(PortRef p, std::string column, SourceLocation where, std::string unit) {
  for (const auto& l : logs_)
    if (l.column == column) throw InputError(where, "duplicate log column '" + column + "'");
  if (column == "time") throw InputError(where, "log column 'time' is reserved");
  logs_.push_back({p, std::move(column), std::move(where), std::move(unit)});
}

std::string Diagram::output_name(PortRef p) const {
  return blocks_[p.block].path + "." + blocks_[p.block].block->outputs_decl()[p.port].name;
}

std::string Diagram::input_name(PortRef p) const {
  return blocks_[p.block].path + "." + blocks_[p.block].block->inputs()[p.port].name;
}

}  // namespace blocksim
