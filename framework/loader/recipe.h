// What the XML loader keeps of a diagram beyond its flat blocks, so that a run can
// rebuild the blocks with other parameter values (framework/studies/diagram_template.h)
// without reading or flattening the file again.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/error.h"
#include "framework/simulation/options.h"

namespace blocksim {

class ParameterScope;

// What flattening keeps so that a run can rebuild the blocks with other parameter
// values. Filled by the XML loader for every diagram it loads.
struct DiagramRecipe {
  struct Entry {
    std::string name, text, unit;
    SourceLocation where;
    int eval_scope = -1;  // scope the text is evaluated in; -1: its own
    std::string doc;      // the <param>'s doc attribute
    std::string origin = "default";  // as ParameterRecord::origin
    SourceLocation set_at;
  };
  struct Scope {
    std::string path;   // "" for the diagram, "plant", "ctrl/position" for instances
    std::string label;  // "diagram 'x'", "subsystem 'plant' (PneumaticActuator)"
    int parent = -1;
    std::vector<Entry> entries;  // definition order, after the load's overrides
  };
  struct Block {
    std::map<std::string, std::string> given;  // parameter texts as written
    int scope = 0;
  };
  std::vector<Scope> scopes;  // [0] is the diagram's; a parent comes before its children
  std::vector<Block> blocks;  // in the flat diagram's block order
  std::vector<std::pair<std::string, std::string>> simulation;  // <simulation> attributes
  SourceLocation simulation_where;
};

// Evaluates the recorded <simulation> attributes over the diagram's scope (the loader
// and the templates share it). Throws InputError naming the attribute.
void apply_simulation_attributes(const DiagramRecipe& recipe, const ParameterScope& scope,
                                 SimulationOptions& options);

}  // namespace blocksim
