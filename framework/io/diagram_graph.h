// A diagram's structure as plain data, for drawings (framework/io/diagram_dot.h),
// the run report and the browser editor: blocks with their named ports, wires with
// their signal names, subsystems as nested frames or collapsed into one node, the
// algebraic loops with their torn signals, and the x/y positions the file gives.
// Built from the flat Diagram and the outline the XML loader keeps of the file
// (framework/model/diagram_outline.h); nothing here runs or compiles anything.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/model/diagram.h"
#include "framework/model/diagram_outline.h"
#include "framework/model/model_layout.h"

namespace blocksim {

struct GraphPort {
  std::string name;
  std::string unit;
};

// A block, or a subsystem drawn collapsed (is_subsystem): then its ports are the
// subsystem's inports and outports.
struct GraphNode {
  std::string id;      // the path: "plant/piston", or "plant" for a collapsed subsystem
  std::string label;   // the last part of the path
  std::string type;    // block type or subsystem type
  std::string parent;  // the enclosing frame's id, "" at the top
  bool is_subsystem = false;
  bool in_loop = false;  // part of an algebraic loop
  std::vector<GraphPort> inputs, outputs;
  std::optional<LayoutPosition> position;
  SourceLocation where;
  // A conditional subsystem's attributes as written (enable, trigger, states, ...);
  // collapsed, its enable or trigger is one more input.
  std::vector<std::pair<std::string, std::string>> conditional;
};

// A subsystem drawn expanded: a frame around its nodes and frames.
struct GraphFrame {
  std::string id, label, type, parent;
  std::optional<LayoutPosition> position;
  SourceLocation where;
  std::vector<std::pair<std::string, std::string>> conditional;  // as GraphNode's
};

// "enabled by en (states reset)", "triggered by clk (falling)"; "" for a plain subsystem.
std::string conditional_label(const std::vector<std::pair<std::string, std::string>>& attributes);

struct GraphWire {
  std::string from_node, from_port;  // a node id and one of its outputs
  std::string to_node, to_port;      // a node id and one of its inputs
  std::string signal;  // the logged name(s) of the driving output, else "block.port" (local names)
  bool in_loop = false;  // inside an algebraic loop (drawn bold)
  bool torn = false;     // carries a torn signal: its readers see the loop's guess
};

struct GraphLoop {
  std::vector<std::string> ports;  // "block.port" of the loop's outputs
  std::vector<std::string> torn;   // those torn
};

struct DiagramGraph {
  std::string name;
  std::vector<GraphFrame> frames;  // a parent before its children
  std::vector<GraphNode> nodes;    // the diagram's block order, collapsed subsystems where their first block was
  std::vector<GraphWire> wires;    // one per distinct (from, to) pair of ports
  std::vector<GraphLoop> loops;
};

// `depth`: subsystems nested at most this deep are frames (1: those at the top
// level), deeper ones one node each; negative: every subsystem a frame; 0: every
// top-level subsystem collapsed. `loops` as find_algebraic_loops(diagram) gives.
DiagramGraph describe_diagram(const Diagram& diagram, const DiagramOutline& outline,
                              const std::vector<AlgebraicLoop>& loops, int depth = -1);

// The graph as JSON text: {"name", "frames": [...], "nodes": [{"id", "label", "type",
// "parent", "subsystem", "in_loop", "inputs": [{"name","unit"}], "outputs", "x", "y",
// "file", "line"}], "wires": [{"from", "from_port", "to", "to_port", "signal",
// "in_loop", "torn"}], "loops": [{"ports", "torn"}]}; x/y only where the file gives them.
std::string graph_json(const DiagramGraph& graph);

}  // namespace blocksim
