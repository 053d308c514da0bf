// The inputs the fuzzers found (tests/fuzz_regressions/<target>/), each run through
// the same body as its fuzz target (fuzz/fuzz_targets.h) in the normal suite, so that
// a fixed crash stays fixed in every build, sanitized or not. A body returns for any
// input; a regression shows up as a crash, a sanitizer report or an exception.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fuzz/fuzz_targets.h"

namespace blocksim {
namespace fuzz_regressions_test {

namespace fs = std::filesystem;
using Body = int (*)(const uint8_t*, size_t);

const std::map<std::string, Body>& bodies() {
  static const std::map<std::string, Body> m{{"xml_loader", fuzzing::xml_loader_input},
                                             {"expression", fuzzing::expression_input},
                                             {"parameter_file", fuzzing::parameter_file_input},
                                             {"cli_options", fuzzing::cli_options_input}};
  return m;
}

TEST(FuzzRegressions, EveryKeptInputIsHandled) {
  const fs::path root = BLOCKSIM_SOURCE_DIR "/tests/fuzz_regressions";
  size_t inputs = 0;
  for (const auto& [target, body] : bodies()) {
    ASSERT_TRUE(fs::is_directory(root / target)) << root / target;
    for (const auto& entry : fs::directory_iterator(root / target)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(EXPECT_EQ(body(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0));
      ++inputs;
    }
  }
  EXPECT_GT(inputs, 0u) << "no regression inputs under " << root;
}

}  // namespace
}  // namespace blocksim
