// Reads a diagram from XML (format: diagrams/README.md): parameters as expressions,
// blocks, subsystem definitions inline or from included files, instances of them
// (parameterised like masked subsystems, nested to any depth), connections, logged
// signals and simulation settings. Subsystems are flattened into one Diagram with
// hierarchical names ("plant/chamberA"). Every error is an InputError
// "FILE:LINE: error: ..." naming the block path, port or parameter.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/model/diagram.h"
#include "framework/model/diagram_outline.h"
#include "framework/simulation/options.h"

namespace blocksim {

struct DiagramRecipe;  // framework/loader/recipe.h

struct LoadOptions {
  // NAME=VALUE (a top-level parameter) or PATH/NAME=VALUE (a parameter of the
  // subsystem instance at PATH). An unknown name is an error.
  std::vector<std::pair<std::string, std::string>> overrides;
  // Where the overrides came from, for messages ("override Kp: ...", "(set by
  // override)"); the command line passes its option name.
  std::string overrides_origin = "override";
  // Where an override (by its NAME or PATH/NAME) was written, when it came from a
  // file (a parameter file's <param>): its errors are reported at that line and say
  // "set by the parameter file". The others are reported at the diagram's <param>.
  std::map<std::string, SourceLocation> override_locations;
  // Texts that stand in for included files, by the file's canonical path: the
  // editor's unsaved edits of a library, loaded as they will be saved.
  std::map<std::string, std::string> file_texts;
};

struct ParameterRecord {
  std::string name;
  std::string text;  // the expression as given (after the overrides)
  std::string unit;
  double value = 0;
  std::string doc;    // the <param>'s doc attribute
  std::string scope;  // "" for the diagram's, the instance path ("plant") for a subsystem's
  // Where the value was set: "default" (the <param>), "instance" (an attribute of the
  // subsystem instance), or the override's origin ("--set", "the parameter file").
  std::string origin = "default";
  SourceLocation set_at;  // that line; empty for a command-line override
};

struct LoadedDiagram {
  Diagram diagram;
  SimulationOptions simulation;  // <simulation> settings over the defaults
  std::vector<ParameterRecord> parameters;  // top-level, in definition order
  std::string file;
  // What DiagramTemplate needs to rebuild the blocks with other parameter values.
  std::shared_ptr<const DiagramRecipe> recipe;
  DiagramOutline outline;  // subsystems, x/y positions, the ports wires pass through
};

LoadedDiagram load_diagram(const std::string& path, const LoadOptions& options = {});
// The same from a string; `path` names it in messages and anchors relative includes.
LoadedDiagram load_diagram_text(const std::string& xml, const std::string& path,
                                const LoadOptions& options = {});

}  // namespace blocksim
