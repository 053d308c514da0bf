// The folder `blocksim serve` hands out. Every path a request names is relative to
// it and is resolved inside it or refused: an absolute path, a `..` component, or a
// path whose symlinks lead out of the folder never reaches the file system's
// readers or writers.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace blocksim::serve {

class ServedTree {
 public:
  // `root` must be an existing directory (InputError otherwise); it is kept canonical.
  explicit ServedTree(const std::filesystem::path& root);

  const std::filesystem::path& root() const { return root_; }

  // The existing regular file `relative` names, canonical; nullopt when refused or absent.
  std::optional<std::filesystem::path> existing_file(const std::string& relative) const;
  // Where `relative` may be written: its folder exists inside the root and the file,
  // if there, is a regular file inside it (a symlink out is refused); nullopt otherwise.
  std::optional<std::filesystem::path> writable_file(const std::string& relative) const;
  // True when `path` (canonical) lies inside the root.
  bool contains(const std::filesystem::path& path) const;
  // The path relative to the root, with '/' separators.
  std::string relative(const std::filesystem::path& path) const;

  // Every *.xml under the root whose top element is <diagram> (not a <library>),
  // relative, sorted; at most `limit`, and never through a directory symlink.
  std::vector<std::string> diagram_files(size_t limit = 2000) const;

 private:
  // The lexical checks: not empty, relative, no `..`, no NUL, no backslash.
  static bool acceptable(const std::string& relative);

  std::filesystem::path root_;
};

}  // namespace blocksim::serve
