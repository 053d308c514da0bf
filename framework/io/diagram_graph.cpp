#include "framework/io/diagram_graph.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

namespace blocksim {
namespace {

int nesting_of(const std::string& path) { return static_cast<int>(std::count(path.begin(), path.end(), '/')) + 1; }

std::string parent_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string last_part(const std::string& path) { return path.substr(path.rfind('/') + 1); }

std::optional<LayoutPosition> position_of(const DiagramOutline& outline, const std::string& path) {
  auto it = outline.positions.find(path);
  if (it == outline.positions.end()) return std::nullopt;
  return it->second;
}

// Which node stands for a block: itself, or the outermost collapsed subsystem
// around it.
class Collapser {
 public:
  Collapser(const DiagramOutline& outline, int depth) : depth_(depth) {
    for (const auto& s : outline.subsystems) subsystems_[s.path] = &s;
  }
  bool is_frame(const std::string& subsystem) const { return depth_ < 0 || nesting_of(subsystem) <= depth_; }
  // The node id for a block path.
  std::string node_of(const std::string& block) const {
    for (std::string at = parent_of(block); !at.empty(); at = parent_of(at))
      if (subsystems_.count(at) && (depth_ >= 0 && nesting_of(at) == depth_ + 1)) return at;
    return block;
  }
  bool is_collapsed(const std::string& node) const {
    auto it = subsystems_.find(node);
    return it != subsystems_.end() && !is_frame(node);
  }
  const SubsystemOutline& subsystem(const std::string& path) const { return *subsystems_.at(path); }

 private:
  int depth_;
  std::map<std::string, const SubsystemOutline*> subsystems_;
};

GraphNode block_node(const BlockInstance& b, const DiagramOutline& outline) {
  GraphNode n{b.path, last_part(b.path), b.type, parent_of(b.path), false, false, {}, {}, position_of(outline, b.path),
              b.where, {}};
  for (const auto& in : b.block->inputs()) n.inputs.push_back({in.name, in.unit});
  for (const auto& out : b.block->outputs_decl()) n.outputs.push_back({out.name, out.unit});
  return n;
}

GraphNode subsystem_node(const SubsystemOutline& s, const DiagramOutline& outline) {
  GraphNode n{s.path, last_part(s.path), s.type, parent_of(s.path), true, false, {}, {}, position_of(outline, s.path),
              s.where, s.conditional};
  for (size_t k = 0; k < s.inports.size(); ++k) n.inputs.push_back({s.inports[k], s.inport_units[k]});
  for (const auto& [name, value] : s.conditional)
    if (name == "enable" || name == "trigger") n.inputs.push_back({name, ""});
  for (size_t k = 0; k < s.outports.size(); ++k) n.outputs.push_back({s.outports[k], s.outport_units[k]});
  return n;
}

// The logged column names of every output, "a, b" when logged twice.
std::map<std::pair<int, int>, std::string> logged_names(const Diagram& d) {
  std::map<std::pair<int, int>, std::string> names;
  for (const auto& log : d.logs()) {
    std::string& name = names[{log.signal.block, log.signal.port}];
    name += (name.empty() ? "" : ", ") + log.column;
  }
  return names;
}

// The port a wire leaves or enters a collapsed subsystem by.
std::string crossing_port(const std::vector<PortCrossing>& via, const std::string& node, bool is_output) {
  for (const auto& c : via)
    if (c.instance == node && c.is_output == is_output) return c.port;
  return "?";
}

struct LoopMembership {
  std::map<std::string, int> loop_of;  // "block.port" -> loop index
  std::set<std::string> torn;
};

LoopMembership membership_of(const std::vector<AlgebraicLoop>& loops) {
  LoopMembership m;
  for (size_t k = 0; k < loops.size(); ++k) {
    for (const auto& p : loops[k].ports) m.loop_of[p] = static_cast<int>(k);
    m.torn.insert(loops[k].tearing.begin(), loops[k].tearing.end());
  }
  return m;
}

// A wire is inside a loop when its reader has an output in the same loop that
// depends directly on the input the wire drives.
bool wire_in_loop(const Diagram& d, const Connection& c, const LoopMembership& m) {
  auto source = m.loop_of.find(d.output_name(c.from));
  if (source == m.loop_of.end()) return false;
  const Block& reader = *d.blocks()[c.to.block].block;
  for (size_t out = 0; out < reader.outputs_decl().size(); ++out) {
    auto target = m.loop_of.find(d.output_name({c.to.block, static_cast<int>(out)}));
    if (target != m.loop_of.end() && target->second == source->second &&
        reader.feeds_through(static_cast<int>(out), c.to.port))
      return true;
  }
  return false;
}

void add_nodes(DiagramGraph& g, const Diagram& d, const DiagramOutline& outline, const Collapser& view) {
  std::set<std::string> added;
  for (const auto& b : d.blocks()) {
    const std::string id = view.node_of(b.path);
    if (!added.insert(id).second) continue;
    g.nodes.push_back(id == b.path ? block_node(b, outline) : subsystem_node(view.subsystem(id), outline));
  }
  for (const auto& s : outline.subsystems)
    if (view.is_frame(s.path))
      g.frames.push_back(
          {s.path, last_part(s.path), s.type, parent_of(s.path), position_of(outline, s.path), s.where, s.conditional});
}

void add_wires(DiagramGraph& g, const Diagram& d, const DiagramOutline& outline, const Collapser& view,
               const LoopMembership& loops) {
  const auto logged = logged_names(d);
  std::map<std::tuple<std::string, std::string, std::string, std::string>, size_t> seen;
  const auto& connections = d.connections();
  for (size_t k = 0; k < connections.size(); ++k) {
    const Connection& c = connections[k];
    const std::vector<PortCrossing> none;
    const auto& via = k < outline.connection_via.size() ? outline.connection_via[k] : none;
    const std::string from = view.node_of(d.blocks()[c.from.block].path);
    const std::string to = view.node_of(d.blocks()[c.to.block].path);
    if (from == to && view.is_collapsed(from)) continue;  // inside one collapsed subsystem
    const Block& driver = *d.blocks()[c.from.block].block;
    GraphWire w{from, view.is_collapsed(from) ? crossing_port(via, from, true) : driver.outputs_decl()[c.from.port].name,
                to,   view.is_collapsed(to) ? crossing_port(via, to, false) : d.blocks()[c.to.block].block->inputs()[c.to.port].name,
                "",   wire_in_loop(d, c, loops), loops.torn.count(d.output_name(c.from)) != 0};
    auto name = logged.find({c.from.block, c.from.port});
    w.signal = name != logged.end() ? name->second : last_part(w.from_node) + "." + w.from_port;
    auto [at, fresh] = seen.emplace(std::make_tuple(w.from_node, w.from_port, w.to_node, w.to_port), g.wires.size());
    if (fresh) {
      g.wires.push_back(std::move(w));
    } else {
      g.wires[at->second].in_loop |= w.in_loop;
      g.wires[at->second].torn |= w.torn;
    }
  }
}

nlohmann::json conditional_json(const std::vector<std::pair<std::string, std::string>>& attributes) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : attributes) j[name] = value;
  return j;
}

}  // namespace

std::string conditional_label(const std::vector<std::pair<std::string, std::string>>& attributes) {
  std::string kind, signal, options;
  for (const auto& [name, value] : attributes) {
    if (name == "enable" || name == "trigger") {
      kind = name == "enable" ? "enabled" : "triggered";
      signal = value;
    } else if (name != "initial_output") {
      options += (options.empty() ? "" : ", ") + (name == "trigger_type" ? value : name + " " + value);
    }
  }
  if (kind.empty()) return "";
  return kind + " by " + signal + (options.empty() ? "" : " (" + options + ")");
}

DiagramGraph describe_diagram(const Diagram& diagram, const DiagramOutline& outline,
                              const std::vector<AlgebraicLoop>& loops, int depth) {
  DiagramGraph g;
  g.name = diagram.name();
  const Collapser view(outline, depth);
  const LoopMembership membership = membership_of(loops);
  add_nodes(g, diagram, outline, view);
  add_wires(g, diagram, outline, view, membership);
  for (const auto& loop : loops) g.loops.push_back({loop.ports, loop.tearing});
  for (auto& node : g.nodes)
    for (const auto& [port, loop] : membership.loop_of)
      if (view.node_of(port.substr(0, port.rfind('.'))) == node.id) node.in_loop = true;
  return g;
}

std::string graph_json(const DiagramGraph& g) {
  using nlohmann::json;
  auto ports = [](const std::vector<GraphPort>& list) {
    json out = json::array();
    for (const auto& p : list) out.push_back({{"name", p.name}, {"unit", p.unit}});
    return out;
  };
  auto place = [](json& j, const std::optional<LayoutPosition>& at, const SourceLocation& where) {
    if (at) j["x"] = at->x, j["y"] = at->y;
    j["file"] = where.file;
    j["line"] = where.line;
  };
  json out{{"name", g.name}, {"frames", json::array()}, {"nodes", json::array()}, {"wires", json::array()},
           {"loops", json::array()}};
  for (const auto& f : g.frames) {
    json j{{"id", f.id}, {"label", f.label}, {"type", f.type}, {"parent", f.parent}};
    if (!f.conditional.empty()) j["conditional"] = conditional_json(f.conditional);
    place(j, f.position, f.where);
    out["frames"].push_back(std::move(j));
  }
  for (const auto& n : g.nodes) {
    json j{{"id", n.id},           {"label", n.label},          {"type", n.type},
           {"parent", n.parent},   {"subsystem", n.is_subsystem}, {"in_loop", n.in_loop},
           {"inputs", ports(n.inputs)}, {"outputs", ports(n.outputs)}};
    if (!n.conditional.empty()) j["conditional"] = conditional_json(n.conditional);
    place(j, n.position, n.where);
    out["nodes"].push_back(std::move(j));
  }
  for (const auto& w : g.wires)
    out["wires"].push_back({{"from", w.from_node}, {"from_port", w.from_port}, {"to", w.to_node},
                            {"to_port", w.to_port}, {"signal", w.signal}, {"in_loop", w.in_loop}, {"torn", w.torn}});
  for (const auto& l : g.loops) out["loops"].push_back({{"ports", l.ports}, {"torn", l.torn}});
  return out.dump(2);
}

}  // namespace blocksim
