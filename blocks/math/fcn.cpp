#include "blocks/math/fcn.h"

#include <muParser.h>

#include <algorithm>
#include <map>
#include <string>
#include <string_view>

#include "framework/error.h"
#include "framework/expression.h"
#include "framework/registry.h"

namespace blocksim::blocks {

void Fcn::declare_params(ParamSchema& s) {
  s.text("expr", std::nullopt,
         "expression in u1..uN (or u when N = 1) and the parameters in scope, e.g. \"K*u1*sin(u2)\"",
         checks::not_empty())
      .expression_of(is_input_name)
      .integer("inputs", "1", "number of scalar inputs N", checks::port_count())
      .sets_port_count("inputs");
}

bool Fcn::is_input_name(const std::string& name) {
  std::string_view digits = name;
  if (name == "u") return true;
  if (name.rfind("in", 0) == 0) digits.remove_prefix(2);
  else if (name.rfind('u', 0) == 0) digits.remove_prefix(1);
  else return false;
  return !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Fcn::Fcn(const Params& p) : parser_(std::make_unique<mu::Parser>()) {
  const int n = p.integer("inputs");
  const std::string& expr = p.text("expr");
  vars_.assign(n, 0.0);
  std::string names =
      n == 1 ? "u, u1, in1" : "u1..u" + std::to_string(n) + ", in1..in" + std::to_string(n);
  try {
    // The parameters it names, as constants (muparser folds them into the bytecode);
    // one named like a built-in constant shadows it.
    const std::map<std::string, double>& scope = p.scope_values("expr");
    parser_->ClearConst();
    for (const auto& [name, value] : builtin_constants())
      if (!scope.count(name)) parser_->DefineConst(name, value);
    for (const auto& [name, value] : scope) parser_->DefineConst(name, value);
    for (int i = 0; i < n; ++i) {
      parser_->DefineVar("u" + std::to_string(i + 1), &vars_[i]);
      parser_->DefineVar("in" + std::to_string(i + 1), &vars_[i]);
    }
    if (n == 1) parser_->DefineVar("u", &vars_[0]);
    // muparser would say "Unexpected token" for a name it does not know; say which.
    std::vector<std::string> used;
    try {
      used = expression_names(expr);
    } catch (const ParamError&) {  // a syntax error: muparser's message below says where
    }
    for (const auto& name : used)
      if (!parser_->GetVar().count(name) && !parser_->GetConst().count(name))
        throw ParamError("expr", "parameter 'expr': cannot compile '" + expr + "': unknown name '" + name +
                                     "' (it may use " + names + ", pi, e and the parameters in scope)",
                         name);
    parser_->SetExpr(expr);
    // muparser parses lazily: the first Eval compiles to bytecode and reports syntax
    // errors and unknown names, so do it here rather than in the first RHS call.
    int results = 0;
    parser_->Eval(results);
    if (results != 1)
      throw ParamError("expr", "parameter 'expr' must give one value, '" + expr + "' gives " +
                                   std::to_string(results) + " (remove the commas)");
  } catch (const mu::Parser::exception_type& e) {
    throw ParamError("expr", "parameter 'expr': cannot compile '" + expr + "': " + e.GetMsg() +
                                 " (it may use " + names + ", pi, e and the parameters in scope)");
  }
  if (n == 1) {
    in_.push_back(declare_input("u", 1));
  } else {
    for (int i = 1; i <= n; ++i) in_.push_back(declare_input("in" + std::to_string(i), 1));
  }
  y_ = declare_output("y", 1, Depends::all_inputs());
}

Fcn::~Fcn() = default;

void Fcn::outputs(const Context& c) const {
  for (size_t i = 0; i < in_.size(); ++i) vars_[i] = c.in(in_[i]);
  // Eval on compiled bytecode uses the parser's preallocated stack: no allocation.
  c.out(y_) = parser_->Eval();
}

}  // namespace blocksim::blocks

BLOCKSIM_REGISTER_BLOCK(blocksim::blocks::Fcn, "Fcn", "math",
                        "y = expr(u1, ..., uN), a muparser expression compiled once")
