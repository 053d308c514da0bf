// The `blocksim` command as a user runs it, for the CLI suites (tests/tools/*cli*_test.cpp):
// a subprocess with its exit code, stdout and stderr, in a scratch directory of the
// test's own, so that suites of several work trees running at once never meet.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace blocksim::cli_testing {

inline const std::string kBinary = BLOCKSIM_BINARY_DIR "/bin/blocksim";

// For the shell: 'it''s' quoted so that no argument is split or expanded.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A command line: `args` followed by `extra`.
inline std::vector<std::string> with_args(std::vector<std::string> args, const std::vector<std::string>& extra) {
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A diagram whose solver fails at t = 0.05: sqrt of a ramp that turns negative
// there gives a non-finite output (exit 3), after 51 rows on the default grid.
inline const char* kNanDiagram = R"xml(<diagram name="nan">
  <block type="Ramp" name="r" start="0.05" slope="-1"/>
  <block type="Fcn" name="root" expr="sqrt(u)"/>
  <block type="Integrator" name="x"/>
  <connect from="r" to="root"/>
  <connect from="root" to="x"/>
  <log signal="root" as="root"/>
  <log signal="x" as="x"/>
  <simulation t_end="0.2"/>
</diagram>
)xml";

struct CliResult {
  int code = -1;  // the exit code; -1 when it did not exit normally
  std::string out, err;
};

// Runs blocksim with these arguments; stderr goes through a file in `scratch`.
// `shell_prefix` goes before the command in the shell ("PATH=/x ", "ulimit -f 1; ").
inline CliResult run_blocksim(const std::vector<std::string>& args, const std::filesystem::path& scratch,
                              const std::string& shell_prefix = "") {
  const std::filesystem::path err = scratch / "stderr.txt";
  std::string cmd = shell_prefix + quote(kBinary);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " 2> " + quote(err.string());
  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  std::filesystem::remove(err);
  return r;
}

// A fixture: a fresh scratch directory per test, removed after it.
class CliTest : public ::testing::Test {
 protected:
  using Result = CliResult;

  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(kBinary)) << kBinary << " is missing: build the blocksim target";
    std::string pattern = (std::filesystem::temp_directory_path() / "blocksim_cli_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }

  Result run(const std::vector<std::string>& args, const std::string& shell_prefix = "") const {
    return run_blocksim(args, dir_, shell_prefix);
  }
  std::filesystem::path path(const std::string& name) const { return dir_ / name; }

  std::filesystem::path dir_;
};

}  // namespace blocksim::cli_testing
