#include "framework/loader/conditional_attributes.h"

#include <algorithm>
#include <cmath>

#include "framework/loader/parameter_scope.h"
#include "framework/near_names.h"
#include "framework/text.h"

namespace blocksim {
namespace {

const std::vector<std::string> kAttributes{"enable", "trigger", "trigger_type", "states", "outputs", "initial_output"};

// One of `allowed`, or InputError naming the subsystem and the nearest choice.
std::string choice(const tinyxml2::XMLElement* el, const SourceLocation& where, const std::string& path,
                   const char* attr, const std::vector<std::string>& allowed, const std::string& fallback) {
  const char* text = el->Attribute(attr);
  if (!text) return fallback;
  const std::string value = trim(text);
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  const std::vector<std::string> near = near_names(value, allowed);
  throw InputError(where, "subsystem '" + path + "': " + attr + " '" + value + "' is not one of " + join(allowed) +
                              (near.empty() ? "" : "; did you mean " + quoted_list(near) + "?"));
}

// An option that only one kind of conditional subsystem has.
void refuse_option(const tinyxml2::XMLElement* el, const SourceLocation& where, const std::string& path,
                   const char* attr, const std::string& why) {
  if (el->Attribute(attr)) throw InputError(where, "subsystem '" + path + "': " + attr + " " + why);
}

double initial_output(const tinyxml2::XMLElement* el, const SourceLocation& where, const std::string& path,
                      const ParameterScope& scope) {
  const char* text = el->Attribute("initial_output");
  if (!text) return 0.0;  // Simulink's default
  double v = 0;
  try {
    v = scope.evaluate(text);
  } catch (const ParamError& e) {
    throw InputError(where, "subsystem '" + path + "': initial_output: " + e.what() + scope.did_you_mean(e));
  }
  if (!std::isfinite(v)) throw InputError(where, "subsystem '" + path + "': initial_output is not finite");
  return v;
}

}  // namespace

bool is_conditional_attribute(const std::string& name) {
  return std::find(kAttributes.begin(), kAttributes.end(), name) != kAttributes.end();
}

std::optional<ConditionalAttributes> read_conditional_attributes(const tinyxml2::XMLElement* el,
                                                                 const std::string& file, const std::string& path,
                                                                 const ParameterScope& enclosing) {
  const SourceLocation where{file, el->GetLineNum()};
  const char* enable = el->Attribute("enable");
  const char* trigger = el->Attribute("trigger");
  if (!enable && !trigger) {
    for (const auto& a : kAttributes)
      refuse_option(el, where, path, a.c_str(), "is an option of a conditional subsystem: give it enable=\"SIGNAL\" or trigger=\"SIGNAL\"");
    return std::nullopt;
  }
  if (enable && trigger)
    throw InputError(where, "subsystem '" + path + "' has both enable and trigger; an enabled and triggered "
                            "subsystem is not supported: put a triggered subsystem inside an enabled one");
  ConditionalAttributes a;
  ConditionalGroup& g = a.group;
  g.path = path;
  g.where = where;
  g.kind = enable ? ConditionKind::Enabled : ConditionKind::Triggered;
  a.signal = trim(enable ? enable : trigger);
  if (a.signal.empty()) throw InputError(where, "subsystem '" + path + "': " + a.port() + " needs a signal (\"block.port\")");
  if (g.kind == ConditionKind::Enabled) {
    refuse_option(el, where, path, "trigger_type", "is an option of a triggered subsystem (trigger=\"SIGNAL\")");
    g.reset_states = choice(el, where, path, "states", {"held", "reset"}, "held") == "reset";
    g.reset_outputs = choice(el, where, path, "outputs", {"held", "reset"}, "held") == "reset";
  } else {
    const char* why = "is an option of an enabled subsystem (a triggered one holds its outputs between triggers)";
    refuse_option(el, where, path, "states", why);
    refuse_option(el, where, path, "outputs", why);
    const std::string edge = choice(el, where, path, "trigger_type", {"rising", "falling", "either"}, "rising");
    g.edge = edge == "rising" ? TriggerEdge::Rising : edge == "falling" ? TriggerEdge::Falling : TriggerEdge::Either;
  }
  g.initial_output = initial_output(el, where, path, enclosing);
  for (const auto& name : kAttributes)
    if (const char* v = el->Attribute(name.c_str())) a.written.emplace_back(name, v);
  return a;
}

}  // namespace blocksim
