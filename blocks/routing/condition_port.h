// EnablePort and TriggerPort: the control input of a conditional subsystem
// (framework/model/conditional_group.h), which the XML loader places inside an
// instance written <subsystem ... enable="SIGNAL"> or trigger="SIGNAL", as
// Simulink's Enable and Trigger blocks sit inside theirs. Not placed by hand.
//   surface "u" = u (either direction): the solver locates every sign change
//   level = 1 where u > 0, 0 where u < 0; where u = 0 exactly, the side a located
//           crossing goes to (u rising through 0: 1), else 0 (not positive)
// The engine reads the level: an enabled subsystem runs while it is 1, a triggered
// one at the instants it changes in the trigger's direction.
// Ports: in u (a scalar: compile checks its width). No outputs, no parameters.
// Modes: level.
#pragma once

#include "framework/block.h"

namespace blocksim::blocks {

class ConditionPort : public Block {
 public:
  explicit ConditionPort(const Params&);
  void outputs(const Context&) const override {}
  void zero_crossings(const Context& c) const override;
  void update_modes(const Context& c) const override;

 private:
  InputPort u_;
  ZeroCrossing sign_;
  Mode level_;
};

class EnablePort : public ConditionPort {
 public:
  using ConditionPort::ConditionPort;
};

class TriggerPort : public ConditionPort {
 public:
  using ConditionPort::ConditionPort;
};

}  // namespace blocksim::blocks
