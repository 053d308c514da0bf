#include "framework/studies/diagram_view.h"

#include "framework/io/diagram_dot.h"
#include "framework/io/graphviz_render.h"
#include "framework/model/compiled_model.h"

namespace blocksim {

DiagramGraph load_diagram_graph(const std::string& path, const LoadOptions& load, int depth) {
  LoadedDiagram loaded = load_diagram(path, load);
  return describe_diagram(loaded.diagram, loaded.outline, find_algebraic_loops(loaded.diagram), depth);
}

std::string diagram_svg(const DiagramGraph& graph) { return render_dot(diagram_dot(graph), "svg"); }

}  // namespace blocksim
