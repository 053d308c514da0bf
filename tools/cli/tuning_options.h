// Command-line syntax shared by `tune` and `sweep` (and `--params` of run/check):
// parameter files and --set as one override list, --vary, --grid, --dist and
// --experiment texts. Every malformed text is an InputError naming the option.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/studies/diagram_template.h"
#include "framework/studies/sweep.h"

namespace blocksim::cli {

// The --params files' values in order, then the --set ones (later wins), as load
// options whose errors name --set.
LoadOptions override_options(const std::vector<std::string>& params_files, const std::vector<std::string>& sets);

// The DIAGRAM argument and its overrides, which every command that loads a diagram takes.
struct DiagramArgs {
  std::string diagram;
  std::vector<std::string> params, sets;
  LoadOptions load_options() const { return override_options(params, sets); }
};
// DIAGRAM, --params and --set; `where` (" in every run") goes into their help.
void add_diagram_options(CLI::App& app, DiagramArgs& a, const std::string& where = "");

// Splits at any of `separators` outside parentheses; pieces trimmed, empty ones dropped.
std::vector<std::string> split_top_level(const std::string& text, const std::string& separators);

// A constant expression ("2.5", "pi/4"); InputError "OPTION 'TEXT': ..." otherwise.
double parse_constant(const std::string& text, const std::string& option, const std::string& whole);

struct VarySpec {
  std::string name;
  double lower = 0, upper = 0;
  std::optional<double> start;
};
VarySpec parse_vary(const std::string& text);           // NAME=LO:HI[:START]
GridAxis parse_grid(const std::string& text);           // NAME=V1,V2,...
Distribution parse_distribution(const std::string& text);  // NAME=normal(MU,SIGMA) | uniform(LO,HI)

// --experiment "ML=5; f=0.5; diagram:FILE; objective:rmse; weight:0.5; t-end:10; error:e"
struct ExperimentSpec {
  std::string text;
  Overrides overrides;
  std::optional<std::string> diagram, objective, error;
  std::optional<double> weight, t_end;
  std::vector<std::pair<std::string, std::string>> extras;  // KEY:VALUE items of the caller's extra keys, in order
};
// `extra_keys`: further KEY:VALUE keys a command accepts (fit's data, match, target).
ExperimentSpec parse_experiment(const std::string& text, const std::vector<std::string>& extra_keys = {});

// Every --vary text parsed; InputError for none or a name varied twice.
std::vector<VarySpec> parse_varies(const std::vector<std::string>& texts);

// The diagrams of a study's experiments, each read and compiled once.
class TemplateCache {
 public:
  explicit TemplateCache(LoadOptions base) : base_(std::move(base)) {}
  std::shared_ptr<const DiagramTemplate> get(const std::string& path);

 private:
  LoadOptions base_;
  std::map<std::string, std::shared_ptr<const DiagramTemplate>> templates_;
};

// InputError "OPTION 'TEXT': diagram FILE has no parameter 'NAME' (parameters: ...)"
// unless the template has it.
void require_parameter(const DiagramTemplate& diagram, const std::string& name, const std::string& option,
                       const std::string& text);

// Whether stderr is a terminal (progress bars) and its width.
bool stderr_is_terminal();
int terminal_columns();

}  // namespace blocksim::cli
