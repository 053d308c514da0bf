// Named parameters as expressions over one another, evaluated lazily in nested
// scopes: a subsystem instance's parameters, then its enclosing diagram's. A cycle is
// an error naming it; an unknown name is an error naming the expression.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/error.h"
#include "framework/expression.h"

namespace blocksim {

class ParameterScope {
 public:
  // `parent` must outlive this scope; names not found here are looked up there.
  explicit ParameterScope(std::string label, const ParameterScope* parent = nullptr)
      : label_(std::move(label)), parent_(parent) {}

  // Defines NAME = TEXT, to be evaluated in `eval_scope` (this scope when null: a
  // default; the enclosing scope for a value given at the instance).
  void define(const std::string& name, std::string text, std::string unit, SourceLocation where,
              const ParameterScope* eval_scope = nullptr);
  bool defines(const std::string& name) const { return entries_.count(name) != 0; }
  // Replaces the text of an existing NAME (an override); evaluated in this scope.
  // Errors in it say "(set by ORIGIN)", at `where` when given (the line the text was
  // written on), else at the definition's line.
  void override_value(const std::string& name, std::string text, std::string origin = "override",
                      const SourceLocation* where = nullptr);

  // Value of NAME here or in an enclosing scope; nullopt if no scope defines it.
  std::optional<double> lookup(const std::string& name) const;
  // Evaluates TEXT (comma-separated expressions allowed) over this scope's names.
  double evaluate(const std::string& text) const;
  NameLookup lookup_function() const {
    return [this](const std::string& n) { return lookup(n); };
  }
  // "; did you mean 'Kp'?" for an error about a name no scope defines, from the names
  // of this scope, the enclosing ones and the built-in constants; "" otherwise.
  std::string did_you_mean(const ParamError& error) const;

  struct Entry {
    std::string name;
    std::string text;
    std::string unit;
    SourceLocation where;
    const ParameterScope* eval_scope = nullptr;
    std::string set_by;  // where an overriding text came from: errors say so
  };
  // Names in definition order with their values (evaluates them all).
  std::vector<std::pair<Entry, double>> evaluated() const;
  const std::string& label() const { return label_; }

 private:
  double value_of(const std::string& name) const;

  std::string label_;
  const ParameterScope* parent_;
  std::vector<std::string> order_;
  std::map<std::string, Entry> entries_;
  mutable std::map<std::string, double> cache_;
  mutable std::vector<std::string> evaluating_;  // for cycle detection
};

}  // namespace blocksim
