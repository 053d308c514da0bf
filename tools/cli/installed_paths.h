// Where the command finds what it ships, whether it runs from the build tree or from
// an installed prefix (cmake --install, the Debian package).
#pragma once

#include <string>

namespace blocksim::cli {

// <prefix>/share/blocksim/diagrams beside an installed `blocksim` (<prefix>/bin);
// the source tree's diagrams/ for the build tree's.
std::string shipped_diagram_dir();

// The browser editor's built files: <prefix>/share/blocksim/editor beside an installed
// `blocksim`; the build tree's web/editor/dist (built from web/editor by npm) otherwise.
std::string editor_asset_dir();

}  // namespace blocksim::cli
