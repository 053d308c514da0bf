#include "framework/expression.h"

#include <muParser.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <string_view>

#include "framework/error.h"
#include "framework/text.h"

namespace blocksim {
namespace {

// muparser binds variables by address; std::map keeps the addresses stable.
using Storage = std::map<std::string, double>;

double* create_variable(const char* name, void* user) {
  return &(*static_cast<Storage*>(user))[name];
}

// muparser's own constants (`_pi`, `_e`) are removed and ours are not defined: a
// constant would win over a variable of the same name, so a diagram parameter named
// `e` would silently read Euler's number. Every name becomes a variable instead, and
// the caller resolves it: the parameters in scope first, then builtin_constant().
void prepare(mu::Parser& p, Storage& storage, const std::string& text) {
  p.ClearConst();
  p.SetVarFactory(create_variable, &storage);
  p.SetExpr(text);
}

// A parameter in scope shadows a built-in constant of the same name.
std::optional<double> resolve(const std::string& name, const NameLookup& lookup) {
  if (std::optional<double> v = lookup ? lookup(name) : std::nullopt) return v;
  return builtin_constant(name);
}

std::string describe(const mu::Parser::exception_type& e) {
  std::string expr = e.GetExpr();  // muparser appends a blank to the text it was given
  while (!expr.empty() && expr.back() == ' ') expr.pop_back();
  return "cannot evaluate '" + expr + "': " + e.GetMsg();
}

// Most parameter texts are a number ("0.35"), a name ("Kp") or a negated one
// ("-umax"); creating a muparser parser costs tens of microseconds, which dominated
// loading a large diagram. Those forms are evaluated here, with muparser's meaning
// (names resolved as resolve() does); anything else, and any name the lookup does
// not know (for muparser's error message), goes to muparser. Returns false when it
// did not handle the text.
bool evaluate_simple(std::string_view text, const NameLookup& lookup, double& value, bool negated = false) {
  const std::string_view t = trim_view(text);
  if (t.empty()) return false;
  if (t[0] == '-' && !negated) {
    if (!evaluate_simple(t.substr(1), lookup, value, true)) return false;
    value = -value;
    return true;
  }
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (digit(t[0]) || (t[0] == '.' && t.size() > 1 && digit(t[1]))) {
    // A decimal literal: digits, one point, an exponent; nothing else.
    size_t i = 0;
    while (i < t.size() && digit(t[i])) ++i;
    if (i < t.size() && t[i] == '.') {
      ++i;
      while (i < t.size() && digit(t[i])) ++i;
    }
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
      ++i;
      if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
      if (i == t.size() || !digit(t[i])) return false;
      while (i < t.size() && digit(t[i])) ++i;
    }
    if (i != t.size()) return false;
    const std::string literal(t);
    errno = 0;
    value = std::strtod(literal.c_str(), nullptr);
    return errno == 0;
  }
  if (!letter(t[0])) return false;
  for (char c : t)
    if (!letter(c) && !digit(c) && c != '_') return false;
  std::optional<double> v = resolve(std::string(t), lookup);
  if (!v) return false;
  value = *v;
  return true;
}

}  // namespace

const std::vector<std::pair<std::string, double>>& builtin_constants() {
  static const std::vector<std::pair<std::string, double>> constants{
      {"pi", M_PI}, {"e", M_E}, {"inf", std::numeric_limits<double>::infinity()}, {"_pi", M_PI}, {"_e", M_E}};
  return constants;
}

std::optional<double> builtin_constant(const std::string& name) {
  for (const auto& [n, v] : builtin_constants())
    if (n == name) return v;
  return std::nullopt;
}

std::vector<std::string> expression_names(const std::string& text) {
  Storage storage;
  mu::Parser p;
  try {
    prepare(p, storage, text);
    std::vector<std::string> names;
    for (const auto& [name, ptr] : p.GetUsedVar()) names.push_back(name);
    return names;
  } catch (const mu::Parser::exception_type& e) {
    throw ParamError("", describe(e));
  }
}

std::vector<double> evaluate_expressions(const std::string& text, const NameLookup& lookup) {
  if (double v = 0; evaluate_simple(text, lookup, v)) return {v};
  Storage storage;
  mu::Parser p;
  try {
    prepare(p, storage, text);
    for (const auto& [name, ptr] : p.GetUsedVar()) {
      std::optional<double> v = resolve(name, lookup);
      if (!v) throw ParamError("", "unknown name '" + name + "' in '" + text + "'", name);
      *ptr = *v;
    }
    int n = 0;
    const double* values = p.Eval(n);
    return std::vector<double>(values, values + n);
  } catch (const mu::Parser::exception_type& e) {
    throw ParamError("", describe(e));
  }
}

double evaluate_expression(const std::string& text, const NameLookup& lookup) {
  if (double v = 0; evaluate_simple(text, lookup, v)) return v;
  auto v = evaluate_expressions(text, lookup);
  if (v.size() != 1)
    throw ParamError("", "expected one value, got " + std::to_string(v.size()) + " in '" +
                             text + "'");
  return v[0];
}

}  // namespace blocksim
