#include "tools/serve/served_tree.h"

#include <tinyxml2.h>

#include <algorithm>
#include <system_error>

#include "framework/error.h"

namespace fs = std::filesystem;

namespace blocksim::serve {

ServedTree::ServedTree(const fs::path& root) {
  std::error_code ec;
  root_ = fs::canonical(root, ec);
  if (ec || !fs::is_directory(root_)) throw InputError("serve: '" + root.string() + "' is not a directory");
}

bool ServedTree::acceptable(const std::string& relative) {
  if (relative.empty() || relative.size() > 4096) return false;
  if (relative.find('\0') != std::string::npos || relative.find('\\') != std::string::npos) return false;
  const fs::path p(relative);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
}

bool ServedTree::contains(const fs::path& path) const {
  auto [r, p] = std::mismatch(root_.begin(), root_.end(), path.begin(), path.end());
  return r == root_.end() && p != path.end();
}

std::string ServedTree::relative(const fs::path& path) const {
  return path.lexically_relative(root_).generic_string();
}

std::optional<fs::path> ServedTree::existing_file(const std::string& relative) const {
  if (!acceptable(relative)) return std::nullopt;
  std::error_code ec;
  const fs::path real = fs::canonical(root_ / relative, ec);  // follows every symlink
  if (ec || !contains(real) || !fs::is_regular_file(real, ec)) return std::nullopt;
  return real;
}

std::optional<fs::path> ServedTree::writable_file(const std::string& relative) const {
  if (!acceptable(relative)) return std::nullopt;
  const fs::path wanted = root_ / relative;
  std::error_code ec;
  const fs::path folder = fs::canonical(wanted.parent_path(), ec);
  if (ec || !(folder == root_ || contains(folder)) || !fs::is_directory(folder)) return std::nullopt;
  const fs::path target = folder / wanted.filename();
  const auto status = fs::symlink_status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) return std::nullopt;  // a symlink, a folder, a device
  return target;
}

namespace {
bool is_diagram_file(const fs::path& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) return false;
  const auto* root = doc.RootElement();
  return root && std::string(root->Name()) == "diagram";
}
}  // namespace

std::vector<std::string> ServedTree::diagram_files(size_t limit) const {
  std::vector<std::string> found;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root_, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end && found.size() < limit; it.increment(ec)) {
    const auto status = it->symlink_status(ec);
    if (ec || !fs::is_regular_file(status) || it->path().extension() != ".xml") continue;
    if (is_diagram_file(it->path())) found.push_back(relative(it->path()));
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace blocksim::serve
