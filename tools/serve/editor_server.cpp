#include "tools/serve/editor_server.h"

#include <httplib.h>
#include <tinyxml2.h>

#include <chrono>

#include "framework/error.h"
#include "framework/io/output_files.h"
#include "tools/serve/access_token.h"
#include "tools/serve/edit_session.h"
#include "tools/serve/diagram_view.h"
#include "tools/serve/palette.h"
#include "tools/serve/simulation_settings.h"
#include "tools/serve/validation.h"

namespace fs = std::filesystem;
using httplib::Request;
using httplib::Response;

namespace blocksim::serve {

namespace {

constexpr const char* kCookie = "blocksim_token";

void send_json(Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

void send_error(Response& res, int status, const std::string& message) { send_json(res, status, {{"error", message}}); }

// The token a request carries: ?token=, the header, or the cookie; "" when none.
std::string token_of(const Request& req) {
  if (req.has_param("token")) return req.get_param_value("token");
  if (req.has_header("X-Blocksim-Token")) return req.get_header_value("X-Blocksim-Token");
  const std::string cookies = req.get_header_value("Cookie");
  const std::string key = std::string(kCookie) + "=";
  for (size_t at = cookies.find(key); at != std::string::npos; at = cookies.find(key, at + 1))
    if (at == 0 || cookies[at - 1] == ' ' || cookies[at - 1] == ';')
      return cookies.substr(at + key.size(), cookies.find(';', at) - at - key.size());
  return "";
}

// The request's JSON object; 400 (and nullopt) when the body is not one.
std::optional<nlohmann::json> json_body(const Request& req, Response& res) {
  nlohmann::json body = nlohmann::json::parse(req.body, nullptr, /*allow_exceptions=*/false);
  if (body.is_discarded() || !body.is_object()) {
    send_error(res, 400, "the request body must be a JSON object");
    return std::nullopt;
  }
  return body;
}

// The diagram `path` names, with the libraries it includes; the error response (and
// nullptr) otherwise.
std::unique_ptr<EditSession> open_diagram(const ServedTree& tree, const nlohmann::json& path, Response& res) {
  if (!path.is_string()) return send_error(res, 400, "'path' must be a string"), nullptr;
  auto file = tree.existing_file(path.get<std::string>());
  if (!file) return send_error(res, 403, "not a file under the served folder: " + path.get<std::string>()), nullptr;
  std::string error;
  auto session = EditSession::open(*file, tree, error);
  if (!session) return send_error(res, 400, path.get<std::string>() + " is not a diagram: " + error), nullptr;
  return session;
}

// A POST of {path, edits, ...}: its body and the diagram it names with the edits
// applied; nullopt once the error response is set (400 for bad edits).
struct EditedRequest {
  nlohmann::json body;
  std::unique_ptr<EditSession> session;
  std::string text;  // the diagram's, edited
};
std::optional<EditedRequest> edited_request(const ServedTree& tree, const Request& req, Response& res) {
  auto body = json_body(req, res);
  if (!body) return std::nullopt;
  auto session = open_diagram(tree, body->value("path", nlohmann::json()), res);
  if (!session) return std::nullopt;
  try {
    if (body->contains("edits")) session->apply((*body)["edits"]);
  } catch (const InputError& e) {
    send_error(res, 400, e.message());
    return std::nullopt;
  }
  std::string text = session->diagram().text();
  return EditedRequest{std::move(*body), std::move(session), std::move(text)};
}

// The view of the session's diagram, its libraries as edited.
nlohmann::json view_of(const EditSession& session, const ServedTree& tree) {
  return diagram_view(session.diagram().doc, session.diagram().path, tree,
                      [&session](const fs::path& path) { return session.library(path); });
}

void write_file(const fs::path& target, const std::string& text) {
  AtomicFile file(target.string());
  file.stream() << text;
  file.commit();
}

}  // namespace

EditorServer::EditorServer(const ServeOptions& options)
    : options_(options), tree_(options.folder), token_(random_token()), http_(std::make_unique<httplib::Server>()),
      runs_(options.max_runs) {
  http_->set_payload_max_length(options_.max_body_bytes);
  http_->set_read_timeout(10);
  http_->set_pre_routing_handler([this](const Request& req, Response& res) {
    return authorised(req, res) ? httplib::Server::HandlerResponse::Unhandled : httplib::Server::HandlerResponse::Handled;
  });
  http_->set_exception_handler([](const Request&, Response& res, std::exception_ptr ep) {
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      send_error(res, 500, std::string("internal error: ") + e.what());
    } catch (...) {
      send_error(res, 500, "internal error");
    }
  });
  http_->set_error_handler([](const Request&, Response& res) {
    if (res.body.empty()) send_error(res, res.status, res.status == 413 ? "request body too large" : "HTTP " + std::to_string(res.status));
  });
  add_routes();
  port_ = options_.port == 0 ? http_->bind_to_any_port("127.0.0.1") : options_.port;
  if (port_ <= 0 || (options_.port != 0 && !http_->bind_to_port("127.0.0.1", options_.port)))
    throw IoError("serve: cannot listen on 127.0.0.1:" + std::to_string(options_.port));
}

EditorServer::~EditorServer() { stop(); }

std::string EditorServer::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/?token=" + token_; }

void EditorServer::listen() { http_->listen_after_bind(); }

void EditorServer::stop() {
  runs_.stop_all();
  if (http_) http_->stop();
}

bool EditorServer::authorised(const Request& req, Response& res) const {
  const std::string given = token_of(req);
  if (given.empty()) return send_error(res, 401, "this server needs the token of the URL blocksim serve printed"), false;
  if (!same_token(token_, given)) return send_error(res, 403, "wrong access token"), false;
  // The page's own requests (scripts, styles) then carry the token as a cookie.
  if (req.has_param("token"))
    res.set_header("Set-Cookie", std::string(kCookie) + "=" + token_ + "; Path=/; HttpOnly; SameSite=Strict");
  return true;
}

void EditorServer::add_routes() {
  http_->Get("/api/diagrams", [this](const Request&, Response& res) { list_diagrams(res); });
  http_->Get("/api/diagram", [this](const Request& req, Response& res) { show_diagram(req, res); });
  http_->Get("/api/palette", [](const Request&, Response& res) { send_json(res, 200, palette_json()); });
  http_->Get("/api/settings", [](const Request&, Response& res) { send_json(res, 200, simulation_settings_json()); });
  http_->Post("/api/validate", [this](const Request& req, Response& res) { validate(req, res); });
  http_->Post("/api/save", [this](const Request& req, Response& res) { save(req, res); });
  http_->Post("/api/runs", [this](const Request& req, Response& res) { start_run(req, res); });
  http_->Get(R"(/api/runs/(\d{1,9})/events)", [this](const Request& req, Response& res) { stream_run(req, res); });
  http_->Post(R"(/api/runs/(\d{1,9})/stop)", [this](const Request& req, Response& res) { stop_run(req, res); });
  if (!options_.assets.empty() && fs::is_directory(options_.assets)) {
    http_->set_mount_point("/", options_.assets);
  } else {
    http_->Get("/", [](const Request&, Response& res) {
      res.set_content("<!doctype html><p>blocksim serve: the editor's files were not built (run tools/bootstrap, "
                      "which builds web/editor with npm); the API under /api works.</p>",
                      "text/html");
    });
  }
}

void EditorServer::list_diagrams(Response& res) const {
  send_json(res, 200, {{"folder", tree_.root().filename().string()}, {"diagrams", tree_.diagram_files()}});
}

void EditorServer::show_diagram(const Request& req, Response& res) const {
  if (!req.has_param("path")) return send_error(res, 400, "missing ?path=");
  const std::string path = req.get_param_value("path");
  auto session = open_diagram(tree_, path, res);
  if (!session) return;
  nlohmann::json view = view_of(*session, tree_);
  view["path"] = path;
  view["validation"] = validate_text(session->diagram().text(), session->diagram().path);
  send_json(res, 200, view);
}

void EditorServer::validate(const Request& req, Response& res) const {
  auto edited = edited_request(tree_, req, res);
  if (!edited) return;
  nlohmann::json verdict = validate_text(edited->text, edited->session->diagram().path, edited->session->changed_texts());
  verdict["view"] = view_of(*edited->session, tree_);
  send_json(res, 200, verdict);
}

void EditorServer::save(const Request& req, Response& res) const {
  auto edited = edited_request(tree_, req, res);
  if (!edited) return;
  const nlohmann::json as = edited->body.value("as", edited->body.value("path", nlohmann::json()));
  if (!as.is_string() || fs::path(as.get<std::string>()).extension() != ".xml")
    return send_error(res, 400, "'as' must name a .xml file");
  auto target = tree_.writable_file(as.get<std::string>());
  if (!target) return send_error(res, 403, "cannot write outside the served folder: " + as.get<std::string>());
  // Every file is checked before any is written: a save is all or nothing.
  std::vector<std::pair<fs::path, std::string>> writes{{*target, edited->text}};
  for (const SourceFile* lib : edited->session->changed_libraries()) {
    auto lib_target = tree_.writable_file(tree_.relative(lib->path));
    if (!lib_target) return send_error(res, 403, "cannot write the library " + tree_.relative(lib->path));
    writes.emplace_back(*lib_target, lib->text());
  }
  nlohmann::json libraries = nlohmann::json::array();
  for (const auto& [path, text] : writes) {
    write_file(path, text);
    if (path != *target) libraries.push_back(tree_.relative(path));
  }
  const auto changed = edited->session->changed_texts();
  send_json(res, 200, {{"saved", tree_.relative(*target)}, {"libraries", libraries},
                       {"validation", validate_text(edited->text, *target, changed)}});
}

void EditorServer::start_run(const Request& req, Response& res) {
  auto edited = edited_request(tree_, req, res);
  if (!edited) return;
  MetricChoice metrics;
  if (const auto m = edited->body.value("metrics", nlohmann::json()); !m.is_null()) {
    auto read_text = [&](const char* key, std::string& out) {
      if (!m.contains(key)) return true;
      if (!m[key].is_string()) return false;
      out = m[key].get<std::string>();
      return true;
    };
    if (!m.is_object() || !read_text("set", metrics.set) || !read_text("signal", metrics.signal) ||
        !read_text("reference", metrics.reference))
      return send_error(res, 400, "'metrics' must be {\"set\", \"signal\", \"reference\"} as texts");
  }
  RunRequest request;
  request.diagram = edited->session->diagram().path.string();
  request.text = std::move(edited->text);
  request.load.file_texts = edited->session->changed_texts();
  const auto id = runs_.start(std::move(request), metrics);
  if (!id) return send_error(res, 429, "already " + std::to_string(options_.max_runs) + " runs under way; stop one first");
  send_json(res, 200, {{"id", *id}});
}

void EditorServer::stream_run(const Request& req, Response& res) {
  auto channel = runs_.find(std::stoi(req.matches[1].str()));
  if (!channel) return send_error(res, 404, "no such run");
  auto cursor = std::make_shared<RunChannel::Cursor>();
  res.set_header("Cache-Control", "no-cache");
  res.set_chunked_content_provider("text/event-stream", [channel, cursor](size_t, httplib::DataSink& sink) {
    const std::string events = channel->next_events(*cursor, std::chrono::milliseconds(250));
    if (!events.empty() && !sink.write(events.data(), events.size())) return false;
    if (cursor->end_sent) sink.done();
    return true;
  });
}

void EditorServer::stop_run(const Request& req, Response& res) {
  auto channel = runs_.find(std::stoi(req.matches[1].str()));
  if (!channel) return send_error(res, 404, "no such run");
  channel->request_stop();
  send_json(res, 200, {{"stopping", true}});
}

}  // namespace blocksim::serve
