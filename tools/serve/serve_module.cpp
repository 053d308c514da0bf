// The module "serve" (serve_module.h): the editor's server and the thread that stops
// it on a signal.
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <thread>

#include "framework/module_entry.h"
#include "tools/cli/exit_codes.h"
#include "tools/serve/serve_module.h"

namespace blocksim::serve {
namespace {

int serve_until_signalled(const ServeOptions& options) {
  // The signals go to the waiting thread below, not to the server's threads, which
  // inherit this mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  EditorServer server(options);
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
  return signal ? 128 + signal : int{cli::kExitIoFailure};
}

constexpr ServeModule kServeModule{serve_until_signalled};

}  // namespace
}  // namespace blocksim::serve

BLOCKSIM_DEFINE_MODULE(serve, blocksim::serve::kServeModule)
