// A diagram file as a drawing: loaded, its algebraic loops found as compile() would
// tear them, described as a DiagramGraph (framework/io/diagram_graph.h), as DOT
// text and rendered by Graphviz. What `blocksim draw`, the run report and the
// browser editor share.
#pragma once

#include <string>

#include "framework/io/diagram_graph.h"
#include "framework/loader/xml_loader.h"

namespace blocksim {

// InputError for a diagram that does not load, or whose widths do not resolve.
DiagramGraph load_diagram_graph(const std::string& path, const LoadOptions& load = {}, int depth = -1);

// The graph drawn as SVG by Graphviz's dot; IoError when Graphviz fails.
std::string diagram_svg(const DiagramGraph& graph);

}  // namespace blocksim
