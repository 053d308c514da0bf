#include "framework/plugin.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "framework/plugin_abi.h"
#include "framework/registry.h"
#include "framework/shared_library.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

using RegisterFunction = void (*)(BlockTypeSink&);

struct PluginState {
  std::vector<LoadedPlugin> loaded;
  std::map<std::string, size_t> by_file;  // canonical path -> index in loaded
};

PluginState& state() {
  static PluginState plugins;
  return plugins;
}

// Collects a library's types so all are checked before any is registered.
class CollectingSink : public BlockTypeSink {
 public:
  void add(BlockType type) override { types.push_back(std::move(type)); }
  std::vector<BlockType> types;
};

// dlclose on every path out unless the library was accepted.
struct LibraryHandle {
  void* handle = nullptr;
  ~LibraryHandle() {
    if (handle) dlclose(handle);
  }
  void* release() { return std::exchange(handle, nullptr); }
};

std::string source_text(const BlockType& type) {
  return type.source.empty() ? "built in (library '" + type.library + "')" : "by " + type.source;
}

// A type the registry already has, or one the library brings twice.
void check_new_types(const std::vector<BlockType>& types, const std::string& file,
                     const SourceLocation& where) {
  std::set<std::string> seen;
  for (const BlockType& type : types) {
    if (const BlockType* existing = Registry::instance().find(type.name))
      throw InputError(where, "block type '" + type.name + "' is defined twice: " + source_text(*existing) +
                                  " and by " + file);
    if (!seen.insert(type.name).second)
      throw InputError(where, "block type '" + type.name + "' is defined twice in " + file);
  }
}

// " FILE" when the message's location is another file (a diagram's <plugin>), else "".
std::string named(const std::string& file, const SourceLocation& where) {
  return where.file == file ? "" : " " + file;
}

void* open_library(const std::string& file, const SourceLocation& where) {
  std::string why;
  void* handle = open_shared_library(file, false, why);
  if (!handle) throw InputError(where, "cannot load block library" + named(file, where) + ": " + why);
  return handle;
}

void check_abi_tag(void* handle, const std::string& file, const SourceLocation& where) {
  const char* tag = shared_library_abi_tag(handle);
  if (!tag)
    throw InputError(where, "not a blocksim block library" + named(file, where) +
                                " (it has no " BLOCKSIM_PLUGIN_ABI_TAG_SYMBOL "; build it with blocksim_add_block_library)");
  if (plugin_abi_tag() != tag)
    throw InputError(where, "block library" + named(file, where) + " was built for '" + tag + "', this blocksim is '" +
                                plugin_abi_tag() + "': rebuild it against this blocksim");
}

std::vector<std::string> search_path_directories() {
  std::vector<std::string> dirs;
  const char* value = std::getenv(kPluginPathVariable);
  std::stringstream in(value ? value : "");
  for (std::string dir; std::getline(in, dir, ':');)
    if (!dir.empty()) dirs.push_back(dir);
  return dirs;
}

}  // namespace

std::string plugin_abi_tag() { return BLOCKSIM_ABI_TAG; }

const LoadedPlugin& load_plugin(const std::string& file, const SourceLocation& requested_by) {
  const std::string path = fs::weakly_canonical(fs::absolute(file)).string();
  const SourceLocation where = requested_by.file.empty() ? SourceLocation{path, 0} : requested_by;
  PluginState& plugins = state();
  if (auto it = plugins.by_file.find(path); it != plugins.by_file.end()) return plugins.loaded[it->second];

  LibraryHandle library{open_library(path, where)};
  check_abi_tag(library.handle, path, where);
  auto register_types = reinterpret_cast<RegisterFunction>(dlsym(library.handle, BLOCKSIM_PLUGIN_REGISTER_SYMBOL));
  if (!register_types)
    throw InputError(where, "not a blocksim block library" + named(path, where) +
                                " (it has no " BLOCKSIM_PLUGIN_REGISTER_SYMBOL ")");
  CollectingSink sink;
  register_types(sink);
  check_new_types(sink.types, path, where);

  LoadedPlugin loaded{path, {}};
  for (BlockType& type : sink.types) {
    loaded.block_types.push_back(type.name);
    type.source = path;
    Registry::instance().add(std::move(type));
  }
  library.release();
  plugins.by_file[path] = plugins.loaded.size();
  plugins.loaded.push_back(std::move(loaded));
  return plugins.loaded.back();
}

std::string resolve_plugin_file(const std::string& file, const std::string& base_dir) {
  const fs::path given(file);
  if (given.is_absolute()) return file;
  const fs::path relative = fs::path(base_dir) / given;
  if (fs::exists(relative)) return relative.string();
  if (given.filename() == given)
    for (const std::string& dir : search_path_directories())
      if (fs::exists(fs::path(dir) / given)) return (fs::path(dir) / given).string();
  return relative.string();
}

void load_plugins_from_search_path() {
  for (const std::string& dir : search_path_directories()) {
    std::error_code error;
    if (!fs::is_directory(dir, error))
      throw InputError(std::string(kPluginPathVariable) + ": '" + dir + "' is not a directory");
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && name.starts_with("lib") && name.ends_with(".so")) files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) load_plugin(f);
  }
}

const std::vector<LoadedPlugin>& loaded_plugins() { return state().loaded; }

}  // namespace blocksim
