// blocksim new-block NAME --dir D: a block library skeleton that builds and passes its
// test as written (tools/cli/block_skeleton.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "framework/error.h"
#include "framework/io/output_files.h"
#include "framework/registry.h"
#include "tools/cli/block_skeleton.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_support.h"

namespace blocksim::cli {

namespace {

struct NewBlockArgs {
  std::string name, dir;
  bool quiet = false;
};

int new_block(const NewBlockArgs& a) {
  if (const BlockType* existing = Registry::instance().find(a.name))
    throw InputError("new-block: block type '" + a.name + "' exists already (library '" + existing->library +
                     "'); blocksim would refuse a second one");
  const std::vector<SkeletonFile> files = block_skeleton(a.name);
  namespace fs = std::filesystem;
  for (const auto& f : files)
    if (fs::exists(fs::path(a.dir) / f.name))
      throw InputError({(fs::path(a.dir) / f.name).string(), 0}, "exists already; new-block overwrites nothing");
  // All written under temporary names first, then renamed: complete or absent.
  std::vector<std::unique_ptr<AtomicFile>> outputs;
  std::ostream& report = report_stream(a.quiet);
  for (const auto& f : files) {
    outputs.push_back(std::make_unique<AtomicFile>((fs::path(a.dir) / f.name).string()));
    outputs.back()->stream() << f.text;
  }
  for (auto& out : outputs) out->commit();
  report << "wrote";
  for (const auto& f : files) report << " " << (fs::path(a.dir) / f.name).string();
  report << "\nbuild and test: cmake -S " << a.dir << " -B " << a.dir << "/build -DCMAKE_PREFIX_PATH=<blocksim prefix>"
            << " && cmake --build " << a.dir << "/build && ctest --test-dir " << a.dir << "/build\n";
  return 0;
}

}  // namespace

Action add_new_block_command(CLI::App& app) {
  auto args = std::make_shared<NewBlockArgs>();
  CLI::App* sub = app.add_subcommand("new-block", "write a block library skeleton: header, source, test, CMakeLists.txt");
  sub->add_option("name", args->name, "block type name, PascalCase (FirstOrderLag)")->required();
  sub->add_option("--dir", args->dir, "directory to write into (created if missing)")->required();
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  return [args]() { return new_block(*args); };
}

}  // namespace blocksim::cli
