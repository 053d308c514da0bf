#include "framework/model/param_binding.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <sstream>
#include <vector>

#include "framework/error.h"
#include "framework/near_names.h"
#include "framework/registry.h"
#include "framework/text.h"

namespace blocksim {
namespace {

bool blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); });
}

std::string lower_trimmed(const std::string& s) {
  std::string out;
  for (unsigned char c : s)
    if (!std::isspace(c)) out += static_cast<char>(std::tolower(c));
  return out;
}

void require_finite(const ParamSpec& spec, double v, const std::string& text) {
  bool ok = spec.allow_infinite ? !std::isnan(v) : std::isfinite(v);
  if (!ok) {
    std::ostringstream s;
    s << "parameter '" << spec.name << "' is not finite: '" << text << "' evaluates to " << v;
    throw ParamError(spec.name, s.str());
  }
}

// An expression Text's names other than its block's own, with their values in scope.
// Syntax errors and unknown names are left to the block, which compiles the text and
// can say what it accepts (its own names among them).
std::map<std::string, double> bind_scope_values(const ParamSpec& spec, const std::string& text,
                                                const NameLookup& lookup) {
  std::map<std::string, double> values;
  try {
    for (const auto& name : scope_names(spec, text))
      if (std::optional<double> v = lookup ? lookup(name) : std::nullopt) values[name] = *v;
  } catch (const ParamError&) {
  }
  return values;
}

}  // namespace

std::vector<std::string> scope_names(const ParamSpec& spec, const std::string& text) {
  switch (spec.kind) {
    case ParamKind::Scalar:
    case ParamKind::Integer:
    case ParamKind::Vector:
      return expression_names(text);
    case ParamKind::Text: {
      if (!spec.own_names) return {};
      std::vector<std::string> names;
      for (auto& n : expression_names(text))
        if (!spec.own_names(n)) names.push_back(std::move(n));
      return names;
    }
    case ParamKind::Bool:
      break;
  }
  return {};
}

ParamValue parse_param_value(const ParamSpec& spec, const std::string& text,
                             const NameLookup& lookup) {
  ParamValue v;
  v.kind = spec.kind;
  try {
    switch (spec.kind) {
      case ParamKind::Scalar:
        v.scalar = evaluate_expression(text, lookup);
        require_finite(spec, v.scalar, text);
        break;
      case ParamKind::Integer: {
        v.scalar = evaluate_expression(text, lookup);
        require_finite(spec, v.scalar, text);
        if (v.scalar != std::round(v.scalar) || std::abs(v.scalar) > 1e9)
          throw ParamError(spec.name, "parameter '" + spec.name + "' must be a whole number, got '" +
                                          text + "'");
        break;
      }
      case ParamKind::Vector:
        if (!blank(text)) {
          std::string inner = text;
          // Accept MATLAB-style brackets: "[1 2 1]" is not muparser, "[1, 2, 1]" is fine.
          const std::string trimmed = trim(text);
          if (trimmed.size() >= 2 && trimmed.front() == '[' && trimmed.back() == ']') {
            inner = trimmed.substr(1, trimmed.size() - 2);
            // MATLAB's "[1 2; 3 4]": a matrix, read row-major (its blocks know the shape).
            const bool commas = inner.find(',') != std::string::npos;
            std::replace(inner.begin(), inner.end(), ';', commas ? ',' : ' ');
            // MATLAB's "[1 3 2]": without commas, whitespace separates the elements.
            if (!commas) {
              std::istringstream words(inner);
              inner = join(std::vector<std::string>(std::istream_iterator<std::string>(words), {}), ",");
            }
          }
          if (!blank(inner)) v.vector = evaluate_expressions(inner, lookup);
        }
        for (double x : v.vector) require_finite(spec, x, text);
        break;
      case ParamKind::Bool: {
        std::string t = lower_trimmed(text);
        if (t == "true" || t == "1" || t == "on" || t == "yes") v.flag = true;
        else if (t == "false" || t == "0" || t == "off" || t == "no") v.flag = false;
        else
          throw ParamError(spec.name, "parameter '" + spec.name +
                                          "' must be true or false, got '" + text + "'");
        break;
      }
      case ParamKind::Text:
        v.text = text;
        if (spec.own_names) v.scope_values = bind_scope_values(spec, text, lookup);
        break;
    }
  } catch (const ParamError& e) {
    if (!e.param().empty()) throw;
    throw ParamError(spec.name, "parameter '" + spec.name + "': " + e.what(), e.unknown_name());
  }
  if (spec.check) {
    if (std::string why = spec.check(v); !why.empty())
      throw ParamError(spec.name, "parameter '" + spec.name + "' " + why);
  }
  return v;
}

Params bind_params(const ParamSchema& schema, const std::map<std::string, std::string>& given,
                   const NameLookup& lookup) {
  for (const auto& [name, text] : given) {
    if (schema.find(name)) continue;
    std::vector<std::string> known;
    for (const ParamSpec& s : schema.specs()) known.push_back(s.name);
    const std::vector<std::string> near = near_names(name, known);
    throw ParamError(name, "unknown parameter '" + name + "'" +
                               (near.empty() ? "" : "; did you mean " + quoted_list(near) + "?") +
                               (known.empty() ? " (this block takes none)" : " (parameters: " + join(known) + ")"));
  }
  Params params;
  for (const auto& spec : schema.specs()) {
    auto it = given.find(spec.name);
    if (it != given.end()) {
      params.set(spec.name, parse_param_value(spec, it->second, lookup));
    } else if (spec.default_text) {
      params.set(spec.name, parse_param_value(spec, *spec.default_text, NameLookup{}));
    } else {
      throw ParamError(spec.name, "missing required parameter '" + spec.name + "' [" +
                                      spec.unit + "]: " + spec.doc);
    }
  }
  return params;
}

std::string port_count_note(const std::string& block_type, const std::string& ports) {
  const BlockType* type = Registry::instance().find(block_type);
  if (!type) return "";
  for (const ParamSpec& spec : type->schema.specs())
    if (spec.sets_port_count == ports) return "; parameter '" + spec.name + "' sets how many " + ports + " there are";
  return "";
}

}  // namespace blocksim
