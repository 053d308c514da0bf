// Parameter files: a set of parameter values to apply to a diagram, as
// `blocksim tune --out` writes them and `blocksim run/check/sweep --params` read them.
//
//   <?xml version="1.0"?>
//   <parameters diagram="closed_loop_cascade" doc="what these values are">
//     <param name="Kp" value="153.2" unit="V/m" doc="..."/>
//     <param name="plant/Cf" value="0.7"/>        <!-- a subsystem instance's parameter -->
//     <tuning objective="..." value="..." .../>   <!-- optional: how they were found -->
//     <state name="plant/piston.x" value="0.25" unit="m"/>  <!-- an initial state -->
//     <operating_point time="0" method="trim" residual="1e-12"/>  <!-- optional -->
//   </parameters>
//
// An operating point (`blocksim trim`) is such a file with <state> entries: `run
// --initial FILE` sets those states (framework/simulation/state_values.h), `--params
// FILE` its parameters, if any. State values are numbers, not expressions.
//
// Values are expressions, like --set values; they apply as --set overrides, in file
// order, before any --set given on the command line.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "framework/error.h"
#include "framework/simulation/state_values.h"

namespace blocksim {

struct ParameterFileEntry {
  std::string name;   // NAME or PATH/NAME
  std::string value;  // expression text
  std::string unit, doc;
  int line = 0;
};

struct ParameterFile {
  std::string path;     // the file read (empty for one built in memory)
  std::string diagram;  // informative: the diagram they were made for
  std::string doc;
  std::vector<ParameterFileEntry> entries;
  // <tuning> attributes (provenance), in order; written when not empty.
  std::vector<std::pair<std::string, std::string>> tuning;
  std::vector<StateValue> states;  // <state>: initial states by name
  std::vector<std::string> state_units;  // per state, "" when none (written only)
  // <operating_point> attributes (provenance), in order; written when not empty.
  std::vector<std::pair<std::string, std::string>> operating_point;

  // NAME=VALUE pairs in file order, for LoadOptions::overrides.
  std::vector<std::pair<std::string, std::string>> overrides() const;
  // Where each overridden NAME was written (this file, its <param> line), for
  // LoadOptions::override_locations.
  std::map<std::string, SourceLocation> override_locations() const;
};

// Throws InputError "FILE:LINE: error: ..." for a missing or malformed file, an
// unknown element or attribute, a missing name or value, or a name given twice.
ParameterFile read_parameter_file(const std::string& path);

// Writes atomically (temporary name, then rename).
void write_parameter_file(const std::string& path, const ParameterFile& file);
void write_parameter_file(std::ostream& out, const ParameterFile& file);

// The shortest text that reads back as exactly `v` ("126.82", "1e-06").
std::string format_number(double v);

}  // namespace blocksim
