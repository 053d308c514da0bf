// The Graphviz module (framework/io/graphviz_render.h): libgvc and its plugins are
// loaded only when a drawing is made.
#include "framework/io/graphviz_render.h"

#include <graphviz/gvc.h>

#include <memory>
#include <mutex>

#include "framework/error.h"
#include "framework/module_entry.h"

namespace blocksim {
namespace {

std::mutex graphviz_mutex;  // libgvc and cgraph are not thread-safe
std::string* graphviz_messages = nullptr;  // set while the mutex is held

int collect_message(char* text) {
  if (graphviz_messages && text) *graphviz_messages += text;
  return 0;
}

// Graphviz's messages end in a newline and may come in pieces.
std::string tidy(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text.empty() ? "no message" : text;
}

// One Graphviz context for the whole process, made on first use and never freed.
// Freeing a context and making another is not safe in one process: the text layout
// plugin (libgvplugin_pango) keeps the last font name it measured, a string that
// gvFreeContext frees, and compares the next label's font with it (AddressSanitizer:
// heap-use-after-free in textspan_size when `reproduce-paper --report` drew its second
// diagram). The context is reachable through this pointer, so it is not a leak.
GVC_t* process_context() {
  static GVC_t* context = gvContext();
  return context;
}

struct Session {
  explicit Session(std::string& messages) : lock(graphviz_mutex) {
    graphviz_messages = &messages;
    previous_handler = agseterrf(collect_message);
    previous_level = agseterr(AGERR);  // warnings (a pos ignored by dot) are not failures
    context = process_context();
  }
  ~Session() {
    if (graph) {
      if (laid_out) gvFreeLayout(context, graph);
      agclose(graph);
    }
    agseterr(previous_level);
    agseterrf(previous_handler);
    graphviz_messages = nullptr;
  }
  std::lock_guard<std::mutex> lock;
  agusererrf previous_handler = nullptr;
  agerrlevel_t previous_level = AGWARN;
  GVC_t* context = nullptr;
  Agraph_t* graph = nullptr;
  bool laid_out = false;
};

std::string render_with_graphviz(const std::string& dot, const std::string& format, const std::string& engine) {
  std::string messages;
  Session gv(messages);
  if (!gv.context) throw IoError("graphviz: cannot create a context");
  gv.graph = agmemread(dot.c_str());
  if (!gv.graph) throw IoError("graphviz: the DOT text does not parse: " + tidy(messages));
  if (gvLayout(gv.context, gv.graph, engine.c_str()) != 0)
    throw IoError("graphviz: layout with '" + engine + "' failed: " + tidy(messages));
  gv.laid_out = true;
  char* data = nullptr;
  unsigned int length = 0;
  if (gvRenderData(gv.context, gv.graph, format.c_str(), &data, &length) != 0 || !data) {
    if (data) gvFreeRenderData(data);
    throw IoError("graphviz: cannot render '" + format + "': " + tidy(messages));
  }
  std::string bytes(data, length);
  gvFreeRenderData(data);
  // Graphviz draws on past some errors (a malformed HTML label becomes the bare node
  // name): a drawing that needed an error message is not the drawing asked for.
  if (!messages.empty()) throw IoError("graphviz: " + tidy(messages));
  return bytes;
}

constexpr GraphvizModule kGraphvizModule{render_with_graphviz};

}  // namespace
}  // namespace blocksim

BLOCKSIM_DEFINE_MODULE(graphviz, blocksim::kGraphvizModule)
