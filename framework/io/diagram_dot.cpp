#include "framework/io/diagram_dot.h"

#include <map>
#include <sstream>

#include "framework/io/html_text.h"

namespace blocksim {
namespace {

constexpr const char* kLoopColour = "#d55e00";  // orange (Okabe-Ito), readable in grey too
constexpr const char* kTornColour = "#cc0000";

// A double-quoted DOT string.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::string port_column(const std::vector<GraphPort>& ports, char side) {
  if (ports.empty()) return "<td border=\"0\"></td>";
  std::string cells = "<td border=\"0\" cellpadding=\"0\"><table border=\"0\" cellspacing=\"0\" cellborder=\"1\">";
  for (size_t k = 0; k < ports.size(); ++k) {
    // Graphviz refuses an empty <font> element (and then draws the bare node name).
    const bool has_unit = !ports[k].unit.empty() && ports[k].unit != "-";
    const std::string unit = has_unit ? "<font point-size=\"7\"> [" + html_escaped(ports[k].unit) + "]</font>" : "";
    cells += "<tr><td port=\"" + std::string(1, side) + std::to_string(k) + "\" bgcolor=\"#f4f4f4\">" +
             html_escaped(ports[k].name) + unit + "</td></tr>";
  }
  return cells + "</table></td>";
}

// A conditional subsystem's marker: its kind, signal and options, in italics.
std::string condition_line(const std::vector<std::pair<std::string, std::string>>& attributes) {
  const std::string label = conditional_label(attributes);
  return label.empty() ? "" : "<br/><font point-size=\"8\"><i>" + html_escaped(label) + "</i></font>";
}

std::string node_statement(const GraphNode& n) {
  const std::string frame = n.in_loop ? kLoopColour : "#333333";
  std::string label = "<<table border=\"" + std::string(n.is_subsystem ? "3" : "1") +
                      "\" style=\"rounded\" cellspacing=\"0\" cellpadding=\"4\" color=\"" + frame + "\"><tr>" +
                      port_column(n.inputs, 'i') + "<td border=\"0\"><b>" + html_escaped(n.label) +
                      "</b><br/><font point-size=\"8\">" + html_escaped(n.type) + "</font>" +
                      condition_line(n.conditional) + "</td>" +
                      port_column(n.outputs, 'o') + "</tr></table>>";
  std::string out = "  " + quoted(n.id) + " [label=" + label + ", tooltip=" + quoted(n.id + " (" + n.type + ")");
  if (n.position) {
    std::ostringstream pos;
    pos << n.position->x << "," << -n.position->y << "!";
    out += ", pos=" + quoted(pos.str());
  }
  return out + "];\n";
}

int index_of(const std::vector<GraphPort>& ports, const std::string& name) {
  for (size_t k = 0; k < ports.size(); ++k)
    if (ports[k].name == name) return static_cast<int>(k);
  return 0;
}

std::string wire_statement(const GraphWire& w, const std::map<std::string, const GraphNode*>& nodes) {
  const GraphNode& from = *nodes.at(w.from_node);
  const GraphNode& to = *nodes.at(w.to_node);
  std::string out = "  " + quoted(w.from_node) + ":o" + std::to_string(index_of(from.outputs, w.from_port)) +
                    ":e -> " + quoted(w.to_node) + ":i" + std::to_string(index_of(to.inputs, w.to_port)) +
                    ":w [label=" + quoted(w.torn ? w.signal + " (torn)" : w.signal);
  if (w.torn) out += ", color=\"" + std::string(kTornColour) + "\", fontcolor=\"" + kTornColour + "\", style=\"bold,dashed\", penwidth=2";
  else if (w.in_loop) out += ", color=\"" + std::string(kLoopColour) + "\", style=bold, penwidth=2";
  return out + "];\n";
}

// The frames and nodes under `parent`, nested.
void write_level(std::ostream& out, const DiagramGraph& g, const std::string& parent, int indent) {
  const std::string pad(indent * 2, ' ');
  for (const auto& n : g.nodes)
    if (n.parent == parent) out << pad << node_statement(n);
  for (const auto& f : g.frames) {
    if (f.parent != parent) continue;
    out << pad << "  subgraph " << quoted("cluster_" + f.id) << " {\n"
        << pad << "    label=<<b>" << html_escaped(f.label) << "</b> : " << html_escaped(f.type)
        << condition_line(f.conditional) << ">;\n"
        << pad << "    style=\"" << (f.conditional.empty() ? "rounded" : "rounded,dashed")
        << "\"; color=\"#888888\"; bgcolor=\"#fbfbfb\"; tooltip=" << quoted(f.id) << ";\n";
    write_level(out, g, f.id, indent + 1);
    out << pad << "  }\n";
  }
}

}  // namespace

std::string diagram_dot(const DiagramGraph& g) {
  std::ostringstream out;
  out << "digraph " << quoted(g.name) << " {\n"
      << "  graph [rankdir=LR, fontname=\"Helvetica\", fontsize=11, nodesep=0.3, ranksep=0.6, newrank=true, inputscale=72];\n"
      << "  node [shape=plaintext, fontname=\"Helvetica\", fontsize=10, margin=0];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=9, arrowsize=0.7];\n";
  write_level(out, g, "", 0);
  std::map<std::string, const GraphNode*> nodes;
  for (const auto& n : g.nodes) nodes[n.id] = &n;
  for (const auto& w : g.wires) out << wire_statement(w, nodes);
  out << "}\n";
  return out.str();
}

}  // namespace blocksim
