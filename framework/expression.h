// Arithmetic expressions (muparser) over named values: diagram parameters,
// block parameters, Fcn inputs. Knows the constants `pi`, `e`, `inf` (and muparser's
// spellings `_pi`, `_e`), but a parameter of the same name shadows them: names are
// resolved through the lookup first. muparser's functions (sin, min, ...) need a
// parenthesis, so a parameter may also be named like one.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace blocksim {

// Resolves a name to its value, or nullopt when the name is unknown.
using NameLookup = std::function<std::optional<double>(const std::string& name)>;

// The built-in constants: pi, e, inf, _pi, _e.
const std::vector<std::pair<std::string, double>>& builtin_constants();
// The value of a built-in constant, or nullopt.
std::optional<double> builtin_constant(const std::string& name);

// Names an expression refers to (the constants' names too: they may be shadowed),
// sorted. Throws ParamError("", why) on a
// syntax error.
std::vector<std::string> expression_names(const std::string& text);

// Evaluates comma-separated expressions ("1, 2*a") to their values. Throws ParamError
// with the reason for syntax errors and unknown names.
std::vector<double> evaluate_expressions(const std::string& text, const NameLookup& lookup);

// One value; an error if the text holds several.
double evaluate_expression(const std::string& text, const NameLookup& lookup);

}  // namespace blocksim
