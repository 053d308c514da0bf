// A diagram read, flattened and compiled once, then instantiated for many runs with
// other parameter values: what sweeps and the tuner run.
//
// Parameters are baked into blocks when they are constructed, so a run with new
// values needs new blocks. The rest is done once: the XML loader keeps, for every
// block of the flat diagram, its type, its parameter texts and the scope they are
// evaluated in, and for every scope (the diagram's and each subsystem instance's)
// its parameter definitions. An instance re-evaluates those scopes with the run's
// overrides, constructs the blocks again and wires them as the first load did
// (connections and logs by port index), then compiles: the file is neither read nor
// flattened again.
//
// Evaluating expressions is most of the cost of a load, so the template also
// records which parameter entries every text refers to (resolved through the scopes
// as ParameterScope does) and keeps every block's bound values. An instance marks
// the entries its overrides reach (theirs, and every entry referring to a reached
// one), evaluates again only the block parameters whose texts refer to a reached
// entry, and takes the kept values for the rest: a run with ML changed evaluates a
// handful of expressions instead of hundreds. The compiled layout (the feedthrough
// sort, tearing and buffer layout, framework/model/model_layout.h) is computed once
// and shared by every instance whose blocks have the same structure
// (same_structure: ports, widths, states, modes, surfaces, sample times); an
// instance constructs its blocks and a workspace only. bench_sweep measures reload
// against reuse.
//
// When a parameter changes a block's structure (an `inputs` count given as an
// expression, say, or a sample time), the instance is loaded from the file afresh
// and compiled, exactly as run_diagram does.
//
// A template is immutable once loaded: instantiate() and run() are const and may be
// called from many threads at once. Every instance owns its blocks, its workspace
// and (through simulate) its solver and SUNDIALS context; the layout they share is
// immutable, so runs give the same numbers whatever the number of threads.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/model/compiled_model.h"
#include "framework/error.h"
#include "framework/loader/recipe.h"
#include "framework/studies/runner.h"
#include "framework/simulation/simulation.h"
#include "framework/loader/xml_loader.h"

namespace blocksim {

class ParameterScope;

using Overrides = std::vector<std::pair<std::string, std::string>>;  // NAME or PATH/NAME, text

struct DiagramInstance {
  std::unique_ptr<CompiledModel> model;
  SimulationOptions simulation;             // <simulation> evaluated with the overrides
  std::vector<ParameterRecord> parameters;  // top level, definition order
  bool reused = false;  // built from the template (false: read from the file again)
};

class DiagramTemplate {
 public:
  // Reads, flattens and compiles `path` once. `base` overrides (--set, --params)
  // apply to every instance, below the per-run ones. Throws InputError.
  static std::shared_ptr<const DiagramTemplate> load(const std::string& path, const LoadOptions& base = {});

  const std::string& file() const { return file_; }
  const std::string& name() const { return name_; }

  // A runnable instance with `overrides` applied over the base ones (later wins).
  // Throws InputError for an unknown name or a value a block rejects.
  DiagramInstance instantiate(const Overrides& overrides = {}) const;
  // instantiate(), the simulation overrides on top of <simulation>, simulate(): the
  // same outcome run_diagram gives for the file with the same overrides.
  RunOutcome run(const Overrides& overrides, const SimulationOverrides& simulation = {}) const;

  // NAME (diagram parameter) or PATH/NAME (parameter of a subsystem instance).
  bool has_parameter(const std::string& name) const;
  // Why `name` names no parameter, with what exists and the nearest names ("did you
  // mean 'plant/ML'?"); empty when it names one.
  std::string unknown_parameter_reason(const std::string& name) const;
  // Its value with the base overrides and `overrides`; InputError when unknown.
  double parameter_value(const std::string& name, const Overrides& overrides = {}) const;
  // The logged columns every instance has (without "time").
  const std::vector<std::string>& log_columns() const { return layout_->log_columns(); }
  // Every parameter of every scope (the diagram's, then each subsystem instance's, in
  // definition order) with its value, text, unit and doc under the base overrides and
  // `overrides`; a default that does not evaluate (no block uses it) has value NaN.
  std::vector<ParameterRecord> parameter_table(const Overrides& overrides = {}) const;
  // The diagram's own parameter names, for messages.
  std::vector<std::string> top_level_parameters() const;

 private:
  DiagramTemplate() = default;
  struct Scopes;
  struct Dependencies;
  // Fresh scopes with the overrides; `overridden` gets their entries (flat indices).
  std::unique_ptr<Scopes> evaluate_scopes(const Overrides& overrides, std::vector<int>* overridden = nullptr) const;
  void find_dependencies();
  std::vector<char> reached_by(const std::vector<int>& overridden) const;
  Diagram construct_blocks(const Scopes& scopes, const std::vector<char>& reached) const;

  std::string path_, file_, name_;
  Overrides base_;
  std::shared_ptr<const DiagramRecipe> recipe_;
  std::unique_ptr<CompiledModel> layout_;  // never simulated: the blocks of the first load
  std::shared_ptr<const Dependencies> deps_;
};

}  // namespace blocksim
