// `blocksim serve`: the browser editor's HTTP server (cpp-httplib). It binds to
// 127.0.0.1 only, hands out the diagrams under one folder (ServedTree), and answers
// only requests that carry its access token (access_token.h). The API:
//
//   GET  /api/diagrams                 the diagram files under the folder
//   GET  /api/diagram?path=P           diagram_view() of P, with validate_text()'s verdict
//   GET  /api/palette                  palette_json()
//   GET  /api/settings                 simulation_settings_json(): the <simulation> panel's fields
//   POST /api/validate {path, edits}   the verdict on P with the edits applied (diagram_edits.h,
//                                      edit_session.h: the top level, <log>s, <simulation>, and
//                                      the insides of subsystem types), with the edited view
//   POST /api/save {path, edits, as}   writes P (or the new file `as`) with the edits applied, and
//                                      the included libraries whose subsystem types they change:
//                                      {"saved", "libraries": [paths], "validation"}
//   POST /api/runs {path, edits, metrics}  starts a run: {"id"}; 429 when too many are running
//   GET  /api/runs/ID/events           the run as server-sent events (run_channel.h)
//   POST /api/runs/ID/stop             asks the run to stop after its current row
//   GET  /...                          the editor's built files (web/editor/dist)
//
// Errors are JSON {"error": "..."}: 400 malformed, 401 no token, 403 a wrong token
// or a path outside the folder, 404 absent, 413 a body over the limit.
#pragma once

#include <memory>
#include <string>

#include "tools/serve/run_registry.h"
#include "tools/serve/served_tree.h"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace blocksim::serve {

struct ServeOptions {
  std::string folder = ".";
  int port = 0;                         // 0: any free port
  std::string assets;                   // the built editor; "" serves a page saying it is missing
  size_t max_body_bytes = 2u << 20;     // a diagram is a few kB; 2 MB is far beyond any
  int max_runs = 2;                     // runs at once (the machine's cores, not the browser's tabs)
};

class EditorServer {
 public:
  // Binds 127.0.0.1:port; IoError when the port cannot be had, InputError for a folder
  // that is not a directory.
  explicit EditorServer(const ServeOptions& options);
  ~EditorServer();

  int port() const { return port_; }
  const std::string& token() const { return token_; }
  std::string url() const;  // http://127.0.0.1:PORT/?token=...
  void listen();            // serves until stop()
  void stop();

 private:
  bool authorised(const httplib::Request& req, httplib::Response& res) const;
  void add_routes();
  void list_diagrams(httplib::Response& res) const;
  void show_diagram(const httplib::Request& req, httplib::Response& res) const;
  void validate(const httplib::Request& req, httplib::Response& res) const;
  void save(const httplib::Request& req, httplib::Response& res) const;
  void start_run(const httplib::Request& req, httplib::Response& res);
  void stream_run(const httplib::Request& req, httplib::Response& res);
  void stop_run(const httplib::Request& req, httplib::Response& res);

  ServeOptions options_;
  ServedTree tree_;
  std::string token_;
  std::unique_ptr<httplib::Server> http_;
  RunRegistry runs_;
  int port_ = 0;
};

}  // namespace blocksim::serve
