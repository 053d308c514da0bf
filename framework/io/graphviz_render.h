// Lays out and renders DOT text with Graphviz's library (libgvc, in the process: no
// `dot` program is run). Used by `blocksim draw` and the HTML run report. libgvc is
// in the module "graphviz" (framework/io/graphviz/, framework/module.h), loaded at the
// first drawing.
#pragma once

#include <string>

namespace blocksim {

// The drawing as bytes in `format` ("svg", "png", or any format libgvc's plugins
// know) laid out by `engine` ("dot", "neato", "fdp"). IoError (exit 4) with
// Graphviz's own message when the text does not parse, the engine or format is
// unknown, or Graphviz reports any error (warnings pass); ModuleUnavailable when the
// module cannot be loaded. Serialised: Graphviz keeps global state.
std::string render_dot(const std::string& dot, const std::string& format, const std::string& engine = "dot");

// The module's table.
struct GraphvizModule {
  std::string (*render)(const std::string& dot, const std::string& format, const std::string& engine);
};

}  // namespace blocksim
