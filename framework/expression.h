// Arithmetic expressions (muparser) over named values: diagram parameters,
// block parameters, Fcn inputs. Adds `pi`, `e` and `inf` to muparser's `_pi`, `_e`.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace blocksim {

// Resolves a name to its value, or nullopt when the name is unknown.
using NameLookup = std::function<std::optional<double>(const std::string& name)>;

// Names an expression refers to, in first-use order. Throws ParamError("", why) on a
// syntax error.
std::vector<std::string> expression_names(const std::string& text);

// Evaluates comma-separated expressions ("1, 2*a") to their values. Throws ParamError
// with the reason for syntax errors and unknown names.
std::vector<double> evaluate_expressions(const std::string& text, const NameLookup& lookup);

// One value; an error if the text holds several.
double evaluate_expression(const std::string& text, const NameLookup& lookup);

}  // namespace blocksim
