// libFuzzer target: the command-line option parser. The input's lines are the
// arguments after `blocksim`; they are parsed by the same subcommands as the real
// command (their actions are not run), and each argument is also read by the option
// texts' own parsers (--vary, --grid, --dist, --experiment, --set, --output-times).
// Bad input must end in CLI::ParseError or InputError.
#include <cstdint>

#include "fuzz/fuzz_targets.h"
#include <sstream>
#include <string>
#include <vector>

#include "framework/error.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_support.h"
#include "tools/cli/tuning_options.h"

namespace {

void parse_option_texts(const std::string& arg) {
  using namespace blocksim;
  using namespace blocksim::cli;
  const auto attempt = [](auto&& parse) {
    try {
      parse();
    } catch (const InputError&) {
    }
  };
  attempt([&] { parse_vary(arg); });
  attempt([&] { parse_grid(arg); });
  attempt([&] { parse_distribution(arg); });
  attempt([&] { parse_experiment(arg); });
  attempt([&] { parse_sets({arg}); });
  attempt([&] { parse_number_list(arg, "--output-times"); });
}

}  // namespace

int blocksim::fuzzing::cli_options_input(const uint8_t* data, size_t size) {
  using namespace blocksim::cli;
  std::vector<std::string> args{"blocksim"};
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line) && args.size() < 64;) args.push_back(line);
  for (size_t i = 1; i < args.size(); ++i) parse_option_texts(args[i]);

  CLI::App app{"blocksim"};
  app.require_subcommand(1);
  // The actions own the state the options write into: kept until the parse is done.
  const auto actions = add_all_commands(app);
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  } catch (const CLI::Error&) {
  } catch (const blocksim::InputError&) {
  }
  return 0;
}
