// `blocksim serve`'s server as the module "serve" (framework/module.h): cpp-httplib
// and the OpenSSL, zlib and brotli it is built with are loaded only by `serve`, not
// by every command (OpenSSL's initialisation alone cost 2.4 M instructions at each
// start, docs/performance.md).
#pragma once

#include "tools/serve/editor_server.h"

namespace blocksim::serve {

struct ServeModule {
  // Serves until SIGINT or SIGTERM; returns 128 + the signal, or exit code 4 when the
  // server stopped listening by itself. Throws what EditorServer's constructor throws.
  int (*serve_until_signalled)(const ServeOptions& options);
};

}  // namespace blocksim::serve
