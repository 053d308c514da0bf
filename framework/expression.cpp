#include "framework/expression.h"

#include <muParser.h>

#include <cmath>
#include <limits>
#include <map>

#include "framework/error.h"

namespace blocksim {
namespace {

// muparser binds variables by address; std::map keeps the addresses stable.
using Storage = std::map<std::string, double>;

double* create_variable(const char* name, void* user) {
  return &(*static_cast<Storage*>(user))[name];
}

void prepare(mu::Parser& p, Storage& storage, const std::string& text) {
  p.DefineConst("pi", M_PI);
  p.DefineConst("e", M_E);
  p.DefineConst("inf", std::numeric_limits<double>::infinity());
  p.SetVarFactory(create_variable, &storage);
  p.SetExpr(text);
}

std::string describe(const mu::Parser::exception_type& e) {
  std::string expr = e.GetExpr();  // muparser appends a blank to the text it was given
  while (!expr.empty() && expr.back() == ' ') expr.pop_back();
  return "cannot evaluate '" + expr + "': " + e.GetMsg();
}

}  // namespace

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
  Storage storage;
  mu::Parser p;
  try {
    prepare(p, storage, text);
    for (const auto& [name, ptr] : p.GetUsedVar()) {
      std::optional<double> v = lookup ? lookup(name) : std::nullopt;
      if (!v) throw ParamError("", "unknown name '" + name + "' in '" + text + "'");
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
  auto v = evaluate_expressions(text, lookup);
  if (v.size() != 1)
    throw ParamError("", "expected one value, got " + std::to_string(v.size()) + " in '" +
                             text + "'");
  return v[0];
}

}  // namespace blocksim
