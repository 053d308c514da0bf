// What the flat Diagram forgets of the file it was flattened from: the subsystem
// instances, the layout positions written as optional x/y attributes, and the
// subsystem ports each wire passes through. The XML loader fills it; drawings
// (framework/io/diagram_graph.h) and editors read it; the engine never does.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/error.h"

namespace blocksim {

// A position in the drawing plane as written in the file (x to the right, y down,
// in the editor's pixels); blocksim only passes it on.
struct LayoutPosition {
  double x = 0, y = 0;
  bool operator==(const LayoutPosition&) const = default;
};

struct SubsystemOutline {
  std::string path;  // "plant", "plant/valve"
  std::string type;  // the <define>'s name
  SourceLocation where;
  std::vector<std::string> inports, outports;  // in definition order
  std::vector<std::string> inport_units, outport_units;  // as declared ("" for none), the same order
  // A conditional subsystem's attributes as written (enable, trigger, trigger_type,
  // states, outputs, initial_output); empty for a plain one.
  std::vector<std::pair<std::string, std::string>> conditional;
};

// One subsystem port a wire passes through on its way from the driving block to
// the reading one.
struct PortCrossing {
  std::string instance;  // subsystem path
  bool is_output = false;  // an outport of the instance (else an inport)
  std::string port;
  bool operator==(const PortCrossing&) const = default;
};

struct DiagramOutline {
  std::vector<SubsystemOutline> subsystems;  // instantiation order: a parent before its children
  std::map<std::string, LayoutPosition> positions;  // by block or subsystem path, where written
  // Per connection of the diagram (the same index): the crossings from source to sink.
  std::vector<std::vector<PortCrossing>> connection_via;
};

}  // namespace blocksim
