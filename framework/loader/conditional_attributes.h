// The conditional-subsystem attributes of a <subsystem> instance (docs/diagrams.md):
//   enable="SIGNAL"   an enabled subsystem; states="held|reset", outputs="held|reset"
//   trigger="SIGNAL"  a triggered subsystem; trigger_type="rising|falling|either"
//   initial_output="EXPR"  the outputs before the subsystem first runs (default 0)
// Read and checked here; the XML loader places the control block and wires SIGNAL to it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <tinyxml2.h>

#include "framework/model/conditional_group.h"

namespace blocksim {

class ParameterScope;

struct ConditionalAttributes {
  ConditionalGroup group;  // kind, edge, resets, initial output, path, where; no blocks yet
  std::string signal;      // the enable or trigger signal as written, named in the enclosing level
  std::vector<std::pair<std::string, std::string>> written;  // the attributes as written, for the outline
  const char* port() const { return group.kind == ConditionKind::Enabled ? "enable" : "trigger"; }
  const char* control_type() const { return group.kind == ConditionKind::Enabled ? "EnablePort" : "TriggerPort"; }
};

// True for the attribute names above (an instance attribute that is no parameter).
bool is_conditional_attribute(const std::string& name);

// The instance's conditional attributes, or none when it has neither enable nor
// trigger. InputError at the element, naming the subsystem, for a bad value (with
// the nearest valid one), both enable and trigger, an option without either, or an
// initial_output that does not evaluate (in `enclosing`, the instance's scope).
std::optional<ConditionalAttributes> read_conditional_attributes(const tinyxml2::XMLElement* el,
                                                                 const std::string& file, const std::string& path,
                                                                 const ParameterScope& enclosing);

}  // namespace blocksim
