// blocksim serve [DIR]: the browser editor for the diagrams under DIR, on
// 127.0.0.1 with an access token in the printed URL (tools/serve/editor_server.h).
// Ctrl-C (or SIGTERM) stops it with exit code 130 (143).
#include "framework/module.h"
#include "tools/cli/commands.h"
#include "tools/cli/installed_paths.h"
#include "tools/serve/serve_module.h"

namespace blocksim::cli {

namespace {

struct ServeArgs {
  serve::ServeOptions options;
};

// The server is the module "serve" (tools/serve/serve_module.h), loaded only here.
int serve(const ServeArgs& a) {
  serve::ServeOptions options = a.options;
  if (options.assets.empty()) options.assets = editor_asset_dir();
  return load_module<serve::ServeModule>("serve", "the editor's HTTP server").serve_until_signalled(options);
}

}  // namespace

Action add_serve_command(CLI::App& app) {
  auto args = std::make_shared<ServeArgs>();
  CLI::App* sub = app.add_subcommand("serve", "the browser editor for the diagrams under DIR (127.0.0.1, with a token)");
  sub->add_option("dir", args->options.folder, "the folder whose diagrams the editor opens and saves (default .)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--port", args->options.port, "port on 127.0.0.1 (default: a free one)")->check(CLI::Range(0, 65535));
  sub->add_option("--max-runs", args->options.max_runs, "simulations at once (default 2)")->check(CLI::Range(1, 64));
  sub->add_option("--assets", args->options.assets, "the built editor to serve (default: the installed one)")
      ->check(CLI::ExistingDirectory);
  return [args]() { return serve(*args); };
}

}  // namespace blocksim::cli
