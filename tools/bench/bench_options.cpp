#include "tools/bench/bench_options.h"

#include <exception>
#include <iostream>

#include "framework/io/output_files.h"

namespace blocksim::bench {

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--reps", o.reps, "repetitions")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--json", o.json, "write the figures as JSON");
  app.add_option("--diagram-dir", o.diagram_dir, "folder of the shipped diagrams")->capture_default_str();
}

int run_bench(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the help, or the error
    return e.get_exit_code() == 0 ? code : 2;
  }
  try {
    return body();
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n";
    return 1;
  }
}

void write_json(const std::string& path, const nlohmann::json& j) {
  AtomicFile file(path);
  file.stream() << j.dump(2) << "\n";
  file.commit();
}

}  // namespace blocksim::bench
