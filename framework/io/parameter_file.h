// Parameter files: a set of parameter values to apply to a diagram, as
// `blocksim tune --out` writes them and `blocksim run/check/sweep --params` read them.
//
//   <?xml version="1.0"?>
//   <parameters diagram="closed_loop_cascade" doc="what these values are">
//     <param name="Kp" value="153.2" unit="V/m" doc="..."/>
//     <param name="plant/Cf" value="0.7"/>        <!-- a subsystem instance's parameter -->
//     <tuning objective="..." value="..." .../>   <!-- optional: how they were found -->
//   </parameters>
//
// Values are expressions, like --set values; they apply as --set overrides, in file
// order, before any --set given on the command line.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "framework/error.h"

namespace blocksim {

struct ParameterFileEntry {
  std::string name;   // NAME or PATH/NAME
  std::string value;  // expression text
  std::string unit, doc;
  int line = 0;
};

struct ParameterFile {
  std::string diagram;  // informative: the diagram they were made for
  std::string doc;
  std::vector<ParameterFileEntry> entries;
  // <tuning> attributes (provenance), in order; written when not empty.
  std::vector<std::pair<std::string, std::string>> tuning;

  // NAME=VALUE pairs in file order, for LoadOptions::overrides.
  std::vector<std::pair<std::string, std::string>> overrides() const;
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
