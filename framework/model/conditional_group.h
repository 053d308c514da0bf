// A conditional subsystem as the flat diagram keeps it: the blocks of one subsystem
// instance that run only while an enable signal is positive (an enabled subsystem)
// or only at the edges of a trigger signal (a triggered subsystem), Simulink's
// semantics. The XML loader makes one from <subsystem ... enable="SIGNAL"> or
// trigger="SIGNAL" (docs/diagrams.md); the engine's part is
// framework/model/conditional_layout.h.
//
// The instance's blocks are contiguous in the diagram: its control block (an
// EnablePort or TriggerPort, blocks/routing/condition_port.h, which reads the signal
// and keeps its level as a mode at located crossings) comes first, then the members,
// nested instances' blocks included.
#pragma once

#include <string>

#include "framework/error.h"

namespace blocksim {

enum class ConditionKind { Enabled, Triggered };
// Which level changes of the trigger signal run a triggered subsystem.
enum class TriggerEdge { Rising, Falling, Either };

struct ConditionalGroup {
  std::string path;  // the subsystem instance, "ctrl" or "plant/ctrl"
  ConditionKind kind = ConditionKind::Enabled;
  TriggerEdge edge = TriggerEdge::Rising;  // triggered only
  // states="reset": an enabled subsystem's states go back to their values at the
  // start of the run when it is enabled again (else held: they resume).
  bool reset_states = false;
  // outputs="reset": an enabled subsystem's outputs go back to their initial values
  // when it is disabled (else held at their last values).
  bool reset_outputs = false;
  // Every member's outputs before the group first runs, and what outputs="reset"
  // returns them to (Simulink's Outport "initial output", 0 by default).
  double initial_output = 0.0;
  int control = -1;  // diagram index of the control block
  int end = -1;      // one past the last member: the members are (control, end)
  SourceLocation where;  // the <subsystem> element
};

// "enabled subsystem 'ctrl'", "triggered subsystem 'sh'", for messages.
inline std::string describe(const ConditionalGroup& g) {
  return std::string(g.kind == ConditionKind::Enabled ? "enabled" : "triggered") + " subsystem '" + g.path + "'";
}

}  // namespace blocksim
