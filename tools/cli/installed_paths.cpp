#include "tools/cli/installed_paths.h"

#include <filesystem>
#include <system_error>

namespace blocksim::cli {

std::string shipped_diagram_dir() {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "blocksim" / "diagrams";
    if (fs::is_directory(installed, error)) return installed.string();
  }
  return BLOCKSIM_DIAGRAM_DIR;
}

}  // namespace blocksim::cli
