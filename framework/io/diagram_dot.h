// A DiagramGraph as Graphviz DOT text, laid out left to right (rankdir=LR) along the
// signal flow:
// - a block is a table: its inputs down the left (each a port "i<k>"), the name and
//   type in the middle, its outputs down the right ("o<k>"); a collapsed subsystem
//   the same, in a double frame;
// - an expanded subsystem is a cluster "cluster_<path>" labelled "name : type";
// - a wire goes from output port to input port, labelled with its signal name;
// - algebraic loops: their blocks and wires in orange, bold; a torn signal's wires
//   red and dashed, labelled "NAME (torn)";
// - a position from the file becomes pos="x,y!" in points (inputscale=72; y negated:
//   Graphviz's y grows upwards), pinned for the neato and fdp engines; dot ignores it.
#pragma once

#include <string>

#include "framework/io/diagram_graph.h"

namespace blocksim {

std::string diagram_dot(const DiagramGraph& graph);

}  // namespace blocksim
