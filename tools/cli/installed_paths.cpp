#include "tools/cli/installed_paths.h"

#include <filesystem>
#include <system_error>

namespace blocksim::cli {

namespace {
// <prefix>/share/blocksim/<name> when `blocksim` runs from <prefix>/bin and it is there.
std::string installed_share_dir(const std::string& name, const std::string& otherwise) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "blocksim" / name;
    if (fs::is_directory(installed, error)) return installed.string();
  }
  return otherwise;
}
}  // namespace

std::string shipped_diagram_dir() { return installed_share_dir("diagrams", BLOCKSIM_DIAGRAM_DIR); }

std::string editor_asset_dir() { return installed_share_dir("editor", BLOCKSIM_EDITOR_ASSET_DIR); }

}  // namespace blocksim::cli
