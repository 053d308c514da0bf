#include "framework/module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "framework/plugin.h"
#include "framework/plugin_abi.h"
#include "framework/shared_library.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

using EntryPoint = const void* (*)();

struct OpenModules {
  std::mutex lock;
  std::map<std::string, const void*> tables;  // by file
};

OpenModules& open_modules() {
  static OpenModules modules;
  return modules;
}

// The folder of this library (libblocksim_api.so), wherever it was installed.
fs::path api_library_directory() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<const void*>(&module_directory), &info) || !info.dli_fname) return fs::current_path();
  return fs::absolute(info.dli_fname).parent_path();
}

const void* open_module(const std::string& name, const std::string& file, const std::string& purpose,
                        ModuleSymbols symbols) {
  const std::string what = "blocksim's " + name + " module " + file + " (needed for " + purpose + ")";
  std::string why;
  void* handle = open_shared_library(file, symbols == ModuleSymbols::Global, why);
  if (!handle) throw ModuleUnavailable("cannot load " + what + ": " + why);
  // Not closed on the failures below: a module's libraries may not unload cleanly,
  // and the process ends on this error anyway.
  const char* tag = shared_library_abi_tag(handle);
  if (!tag) throw ModuleUnavailable("cannot use " + what + ": it is not a blocksim module (no " BLOCKSIM_PLUGIN_ABI_TAG_SYMBOL ")");
  if (plugin_abi_tag() != tag)
    throw ModuleUnavailable("cannot use " + what + ": it was built for '" + std::string(tag) + "', this blocksim is '" +
                            plugin_abi_tag() + "'");
  const std::string entry_name = "blocksim_module_" + name;
  auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, entry_name.c_str()));
  if (!entry) throw ModuleUnavailable("cannot use " + what + ": it is not the " + name + " module (no " + entry_name + ")");
  return entry();
}

}  // namespace

std::string module_directory() {
  const char* dir = std::getenv(kModuleDirVariable);
  if (dir && *dir) return dir;
  return (api_library_directory() / "blocksim").string();
}

std::string module_file(const std::string& name) {
  return (fs::path(module_directory()) / ("blocksim_" + name + ".so")).string();
}

const void* load_module_table(const std::string& name, const std::string& purpose, ModuleSymbols symbols) {
  const std::string file = module_file(name);
  OpenModules& modules = open_modules();
  std::lock_guard<std::mutex> one_at_a_time(modules.lock);
  auto it = modules.tables.find(file);
  if (it == modules.tables.end()) it = modules.tables.emplace(file, open_module(name, file, purpose, symbols)).first;
  return it->second;
}

}  // namespace blocksim
