// Checks the names of NAME=VALUE overrides (the command line, parameter files, sweeps, the tuner)
// against every scope of a loaded diagram, so that a misspelt name is an error that
// names the diagram file, the scope that lacks it, the parameters it has and the
// nearest names anywhere in the diagram ("did you mean 'plant/ML'?"). Exit code 2.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace blocksim {

struct DiagramRecipe;  // framework/loader/recipe.h

// Every settable name: "NAME" for the diagram's parameters, "PATH/NAME" for a
// subsystem instance's, in scope order.
std::vector<std::string> parameter_paths(const DiagramRecipe& recipe);

// Why `full` (NAME or PATH/NAME) names no parameter, with what does exist; empty
// when it names one.
std::string unknown_parameter(const DiagramRecipe& recipe, const std::string& full);

struct SourceLocation;  // framework/error.h

// Throws InputError("FILE: error: ORIGIN NAME: ...") for the first override that
// names no parameter; `origin` says where the overrides came from. An override with
// an entry in `locations` (one from a parameter file) is reported at that line.
void check_overrides(const DiagramRecipe& recipe, const std::string& file,
                     const std::vector<std::pair<std::string, std::string>>& overrides,
                     const std::string& origin = "override",
                     const std::map<std::string, SourceLocation>& locations = {});

}  // namespace blocksim
