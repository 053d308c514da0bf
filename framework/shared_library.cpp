#include "framework/shared_library.h"

#include <dlfcn.h>

#include "framework/plugin_abi.h"

namespace blocksim {

void* open_shared_library(const std::string& path, bool global, std::string& why) {
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL));
  if (!handle) {
    const char* message = dlerror();
    why = message ? message : "unknown dlopen error";
  }
  return handle;
}

const char* shared_library_abi_tag(void* handle) {
  return static_cast<const char*>(dlsym(handle, BLOCKSIM_PLUGIN_ABI_TAG_SYMBOL));
}

}  // namespace blocksim
