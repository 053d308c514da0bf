#include "framework/io/graphviz_render.h"

#include "framework/module.h"

namespace blocksim {

std::string render_dot(const std::string& dot, const std::string& format, const std::string& engine) {
  return load_module<GraphvizModule>("graphviz", "drawing diagrams with Graphviz").render(dot, format, engine);
}

}  // namespace blocksim
