#include "framework/loader/parameter_scope.h"

#include "framework/near_names.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/loader/load_limits.h"

namespace blocksim {
namespace {

// Definitions being evaluated on this thread, over every scope: each one is a
// recursion through muparser's callback (sweeps load diagrams on several threads).
thread_local int evaluation_depth = 0;

struct DepthGuard {
  DepthGuard() { ++evaluation_depth; }
  ~DepthGuard() { --evaluation_depth; }
  DepthGuard(const DepthGuard&) = delete;
  DepthGuard& operator=(const DepthGuard&) = delete;
};

// "a -> b -> ... -> y -> z": the ends of a long chain.
std::string chain_text(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names.size() > 8 && i == 3) {
      out += "... -> ";
      i = names.size() - 4;
    }
    out += names[i] + " -> ";
  }
  return out;
}

}  // namespace

void ParameterScope::define(const std::string& name, std::string text, std::string unit,
                            SourceLocation where, const ParameterScope* eval_scope) {
  if (auto it = entries_.find(name); it != entries_.end())
    throw InputError(where, "parameter '" + name + "' is defined twice in " + label_ +
                                " (first at line " + std::to_string(it->second.where.line) + ")");
  order_.push_back(name);
  entries_[name] = Entry{name, std::move(text), std::move(unit), std::move(where), eval_scope, {}};
}

void ParameterScope::override_value(const std::string& name, std::string text, std::string origin,
                                    const SourceLocation* where) {
  Entry& e = entries_.at(name);
  if (where) e.where = *where;
  e.text = std::move(text);
  e.eval_scope = nullptr;
  e.set_by = std::move(origin);
  cache_.clear();
}

std::string ParameterScope::did_you_mean(const ParamError& error) const {
  if (error.unknown_name().empty()) return "";
  std::vector<std::string> names;
  for (const ParameterScope* s = this; s; s = s->parent_)
    names.insert(names.end(), s->order_.begin(), s->order_.end());
  for (const auto& [constant, value] : builtin_constants()) names.push_back(constant);
  const std::vector<std::string> near = near_names(error.unknown_name(), names);
  return near.empty() ? "" : "; did you mean " + quoted_list(near) + "?";
}

std::optional<double> ParameterScope::lookup(const std::string& name) const {
  if (entries_.count(name)) return value_of(name);
  if (parent_) return parent_->lookup(name);
  return std::nullopt;
}

double ParameterScope::value_of(const std::string& name) const {
  if (auto c = cache_.find(name); c != cache_.end()) return c->second;
  const Entry& e = entries_.at(name);
  if (std::find(evaluating_.begin(), evaluating_.end(), name) != evaluating_.end()) {
    std::string cycle;
    auto start = std::find(evaluating_.begin(), evaluating_.end(), name);
    for (auto it = start; it != evaluating_.end(); ++it) cycle += *it + " -> ";
    evaluating_.clear();
    throw InputError(e.where, "parameters form a cycle: " + cycle + name);
  }
  if (evaluation_depth >= limits::kMaxParameterDepth) {
    std::string chain = chain_text(evaluating_) + name;
    evaluating_.clear();
    throw InputError(e.where, "parameter '" + name + "' in " + label_ + " is defined through a chain of more than " +
                                  std::to_string(limits::kMaxParameterDepth) + " parameters (" + chain +
                                  "); define it with fewer steps");
  }
  const DepthGuard depth;
  evaluating_.push_back(name);
  double v = 0;
  const ParameterScope* scope = e.eval_scope ? e.eval_scope : this;
  try {
    v = evaluate_expression(e.text, scope->lookup_function());
  } catch (const ParamError& err) {
    evaluating_.clear();
    throw InputError(e.where, "parameter '" + name + "' in " + label_ + (e.set_by.empty() ? "" : " (set by " + e.set_by + ")") +
                                  ": " + err.what() + scope->did_you_mean(err));
  }
  evaluating_.pop_back();
  if (!std::isfinite(v)) {
    std::ostringstream s;
    s << "parameter '" << name << "' in " << label_ << (e.set_by.empty() ? "" : " (set by " + e.set_by + ")")
      << " is not finite: '" << e.text
      << "' evaluates to " << v;
    throw InputError(e.where, s.str());
  }
  cache_[name] = v;
  return v;
}

double ParameterScope::evaluate(const std::string& text) const {
  return evaluate_expression(text, lookup_function());
}

std::vector<std::pair<ParameterScope::Entry, double>> ParameterScope::evaluated() const {
  std::vector<std::pair<Entry, double>> out;
  for (const auto& n : order_) out.emplace_back(entries_.at(n), value_of(n));
  return out;
}

}  // namespace blocksim
