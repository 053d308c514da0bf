#include "framework/param.h"

#include <cmath>

#include "framework/error.h"
#include "framework/text.h"

namespace blocksim {

const char* to_string(ParamKind kind) {
  switch (kind) {
    case ParamKind::Scalar: return "scalar";
    case ParamKind::Integer: return "integer";
    case ParamKind::Vector: return "vector";
    case ParamKind::Bool: return "bool";
    case ParamKind::Text: return "text";
  }
  return "?";
}

ParamSchema& ParamSchema::add(ParamSpec spec) {
  specs_.push_back(std::move(spec));
  return *this;
}

ParamSchema& ParamSchema::scalar(std::string name, std::string unit,
                                 std::optional<std::string> def, std::string doc,
                                 ParamCheck check) {
  return add({std::move(name), ParamKind::Scalar, std::move(unit), std::move(def),
              std::move(check), std::move(doc)});
}

ParamSchema& ParamSchema::integer(std::string name, std::optional<std::string> def,
                                  std::string doc, ParamCheck check) {
  return add({std::move(name), ParamKind::Integer, "-", std::move(def), std::move(check),
              std::move(doc)});
}

ParamSchema& ParamSchema::vector(std::string name, std::string unit,
                                 std::optional<std::string> def, std::string doc,
                                 ParamCheck check) {
  return add({std::move(name), ParamKind::Vector, std::move(unit), std::move(def),
              std::move(check), std::move(doc)});
}

ParamSchema& ParamSchema::flag(std::string name, bool def, std::string doc) {
  return add({std::move(name), ParamKind::Bool, "-", def ? "true" : "false", {}, std::move(doc)});
}

ParamSchema& ParamSchema::text(std::string name, std::optional<std::string> def,
                               std::string doc, ParamCheck check) {
  return add({std::move(name), ParamKind::Text, "-", std::move(def), std::move(check),
              std::move(doc)});
}

ParamSchema& ParamSchema::allow_infinite() {
  if (!specs_.empty()) specs_.back().allow_infinite = true;
  return *this;
}

ParamSchema& ParamSchema::sets_port_count(std::string ports) {
  if (!specs_.empty()) specs_.back().sets_port_count = std::move(ports);
  return *this;
}

ParamSchema& ParamSchema::file_path() {
  if (!specs_.empty() && specs_.back().kind == ParamKind::Text) specs_.back().file_path = true;
  return *this;
}

ParamSchema& ParamSchema::expression_of(OwnNames own) {
  if (!specs_.empty() && specs_.back().kind == ParamKind::Text) specs_.back().own_names = std::move(own);
  return *this;
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

const ParamValue& Params::get(const std::string& name, ParamKind kind) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw ParamError(name, "parameter '" + name + "' is not set");
  if (it->second.kind != kind)
    throw ParamError(name, "parameter '" + name + "' is a " + to_string(it->second.kind) +
                               ", read as a " + to_string(kind));
  return it->second;
}

double Params::scalar(const std::string& name) const { return get(name, ParamKind::Scalar).scalar; }
int Params::integer(const std::string& name) const {
  return static_cast<int>(get(name, ParamKind::Integer).scalar);
}
const std::vector<double>& Params::vector(const std::string& name) const {
  return get(name, ParamKind::Vector).vector;
}
bool Params::flag(const std::string& name) const { return get(name, ParamKind::Bool).flag; }
const std::string& Params::text(const std::string& name) const {
  return get(name, ParamKind::Text).text;
}
const std::map<std::string, double>& Params::scope_values(const std::string& name) const {
  return get(name, ParamKind::Text).scope_values;
}

namespace checks {
namespace {

// Applies a per-number predicate to a scalar, an integer or every vector element.
ParamCheck each_number(std::function<bool(double)> ok, std::string requirement) {
  return [ok = std::move(ok), requirement = std::move(requirement)](const ParamValue& v) {
    auto bad = [&](double x) { return "must be " + requirement + ", got " + message_number(x); };
    if (v.kind == ParamKind::Vector) {
      for (double x : v.vector)
        if (!ok(x)) return bad(x);
      return std::string();
    }
    return ok(v.scalar) ? std::string() : bad(v.scalar);
  };
}
}  // namespace

ParamCheck positive() { return each_number([](double x) { return x > 0; }, "> 0"); }
ParamCheck nonnegative() { return each_number([](double x) { return x >= 0; }, ">= 0"); }
ParamCheck greater_than(double lo) {
  return each_number([lo](double x) { return x > lo; }, "> " + message_number(lo));
}
ParamCheck in_range(double lo, double hi) {
  return each_number([lo, hi](double x) { return x >= lo && x <= hi; },
                     "in [" + message_number(lo) + ", " + message_number(hi) + "]");
}
ParamCheck not_empty() {
  return [](const ParamValue& v) {
    bool empty = v.kind == ParamKind::Vector ? v.vector.empty() : v.text.empty();
    return empty ? std::string("must not be empty") : std::string();
  };
}
ParamCheck chars_in(std::string allowed) {
  return [allowed](const ParamValue& v) {
    if (v.text.empty()) return std::string("must not be empty");
    for (char c : v.text)
      if (allowed.find(c) == std::string::npos)
        return "may contain only the characters '" + allowed + "', got '" + v.text + "'";
    return std::string();
  };
}
ParamCheck one_of(std::vector<std::string> choices) {
  return [choices](const ParamValue& v) {
    for (const auto& c : choices)
      if (v.text == c) return std::string();
    return "must be one of " + join(choices) + ", got '" + v.text + "'";
  };
}
ParamCheck all_of(std::vector<ParamCheck> parts) {
  return [parts](const ParamValue& v) {
    for (const auto& p : parts)
      if (auto why = p(v); !why.empty()) return why;
    return std::string();
  };
}
ParamCheck port_count(int lo) {
  return [lo](const ParamValue& v) {
    const double n = v.kind == ParamKind::Text ? static_cast<double>(v.text.size()) : v.scalar;
    if (n >= lo && n <= limits::kMaxPorts) return std::string();
    return std::string(v.kind == ParamKind::Text ? "must hold " : "must be ") + "between " + message_number(lo) + " and " +
           message_number(limits::kMaxPorts) + (v.kind == ParamKind::Text ? " characters (one per port), got " : " ports, got ") +
           message_number(n);
  };
}
}  // namespace checks

}  // namespace blocksim
