// blocksim serve [DIR]: the browser editor for the diagrams under DIR, on
// 127.0.0.1 with an access token in the printed URL (tools/serve/editor_server.h).
// Ctrl-C (or SIGTERM) stops it with exit code 130 (143).
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <thread>

#include "tools/cli/commands.h"
#include "tools/cli/exit_codes.h"
#include "tools/cli/installed_paths.h"
#include "tools/serve/editor_server.h"

namespace blocksim::cli {

namespace {

struct ServeArgs {
  serve::ServeOptions options;
};

int serve_until_signalled(const ServeArgs& a) {
  // The signals go to the waiting thread below, not to the server's threads, which
  // inherit this mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  serve::ServeOptions options = a.options;
  if (options.assets.empty()) options.assets = editor_asset_dir();
  serve::EditorServer server(options);
  std::cout << "blocksim serve: the diagrams under " << std::filesystem::canonical(options.folder).string()
            << "\n  open " << server.url() << "\n  (Ctrl-C stops the server)" << std::endl;
  std::atomic<int> received{0};
  std::thread waiter([&] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    received = signal;
    server.stop();
  });
  server.listen();
  const int signal = received;
  if (!signal) pthread_kill(waiter.native_handle(), SIGTERM);  // listen failed by itself: release the waiter
  waiter.join();
  if (!signal) std::cerr << "blocksim serve: error: the server stopped listening\n";
  return signal ? 128 + signal : int{kExitIoFailure};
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
  return [args]() { return serve_until_signalled(*args); };
}

}  // namespace blocksim::cli
