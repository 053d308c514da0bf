// What the fuzz targets share: a sandbox folder of their own for the files a target
// writes (included libraries, parameter files), and the split of one input into
// several texts.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace blocksim::fuzzing {

// A fresh folder under $TMPDIR for this process, removed at exit.
inline const std::filesystem::path& sandbox() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "blocksim_fuzz_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(sandbox(), ignored);
    });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// The input cut at each line "====" into at most `parts` texts (the rest in the last).
inline std::vector<std::string> split_input(const uint8_t* data, size_t size, size_t parts) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const std::string mark = "\n====\n";
  std::vector<std::string> out;
  size_t from = 0;
  while (out.size() + 1 < parts) {
    const size_t at = all.find(mark, from);
    if (at == std::string::npos) break;
    out.push_back(all.substr(from, at - from));
    from = at + mark.size();
  }
  out.push_back(all.substr(from));
  return out;
}

}  // namespace blocksim::fuzzing
