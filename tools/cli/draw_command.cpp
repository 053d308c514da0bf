// blocksim draw DIAGRAM -o FILE.svg|.png|.dot|.json: the diagram as a picture
// (framework/studies/diagram_view.h), rendered in the process by libgvc.
#include <filesystem>
#include <iostream>

#include "framework/error.h"
#include "framework/io/diagram_dot.h"
#include "framework/io/graphviz_render.h"
#include "framework/io/output_files.h"
#include "framework/studies/diagram_view.h"
#include "tools/cli/commands.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {

struct DrawArgs {
  DiagramArgs input;
  std::string out;
  int depth = -1;
  std::string engine = "dot";
};

// The file's contents for its extension; InputError naming -o for another.
std::string drawing_for(const std::string& path, const DiagramGraph& graph, const std::string& engine) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".dot" || ext == ".gv") return diagram_dot(graph);
  if (ext == ".json") return graph_json(graph) + "\n";
  if (ext == ".svg" || ext == ".png") return render_dot(diagram_dot(graph), ext.substr(1), engine);
  throw InputError("-o '" + path + "': unknown drawing format '" + ext + "' (.svg, .png, .dot, .gv, .json)");
}

int draw(const DrawArgs& a) {
  const DiagramGraph graph = load_diagram_graph(a.input.diagram, a.input.load_options(), a.depth);
  const std::string bytes = drawing_for(a.out, graph, a.engine);  // before any file is opened
  OutputSet outputs;
  AtomicFile& file = outputs.add(a.out);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.finish();
  outputs.commit();
  return 0;
}

}  // namespace

Action add_draw_command(CLI::App& app) {
  auto args = std::make_shared<DrawArgs>();
  CLI::App* sub = app.add_subcommand(
      "draw", "draw a diagram (Graphviz): blocks with their ports, signal names, subsystems, algebraic loops");
  add_diagram_options(*sub, args->input);
  sub->add_option("-o,--out", args->out, "FILE.svg, .png, .dot (Graphviz text) or .json (the graph as data)")
      ->required();
  sub->add_option("--depth", args->depth,
                  "draw subsystems nested up to N deep as frames, deeper ones as one block (0: every subsystem "
                  "collapsed; default: all expanded)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--engine", args->engine, "Graphviz layout: dot (left to right, default), or neato/fdp, which "
                                            "pin blocks that have x/y in the file")
      ->check(CLI::IsMember({"dot", "neato", "fdp"}));
  return [args]() { return draw(*args); };
}

}  // namespace blocksim::cli
