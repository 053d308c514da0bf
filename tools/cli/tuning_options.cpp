#include "tools/cli/tuning_options.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "framework/error.h"
#include "framework/expression.h"
#include "framework/io/parameter_file.h"
#include "framework/text.h"
#include "tools/cli/run_support.h"
#include "tools/cli/option_error.h"

namespace blocksim::cli {

namespace {

// NAME=REST with a non-empty NAME and REST.
std::pair<std::string, std::string> name_and_value(const std::string& text, const std::string& option,
                                                   const std::string& form) {
  auto eq = text.find('=');
  if (eq == std::string::npos) throw option_error(option, text, "expected " + form);
  std::string name = trim(text.substr(0, eq)), value = trim(text.substr(eq + 1));
  if (name.empty() || value.empty()) throw option_error(option, text, "expected " + form);
  return {name, value};
}

}  // namespace

LoadOptions override_options(const std::vector<std::string>& params_files, const std::vector<std::string>& sets) {
  LoadOptions out;
  out.overrides_origin = "--set";
  for (const auto& f : params_files) {
    const ParameterFile file = read_parameter_file(f);
    auto o = file.overrides();
    out.overrides.insert(out.overrides.end(), o.begin(), o.end());
    for (auto& [name, where] : file.override_locations()) out.override_locations[name] = where;
  }
  auto s = parse_sets(sets);
  out.overrides.insert(out.overrides.end(), s.begin(), s.end());
  // A --set after a file's value is the one that counts: its errors name --set.
  for (const auto& [name, value] : s) out.override_locations.erase(name);
  return out;
}

void add_diagram_options(CLI::App& app, DiagramArgs& a, const std::string& where) {
  app.add_option("diagram", a.diagram, "diagram XML file")->required()->check(CLI::ExistingFile);
  app.add_option("--params", a.params,
                 "parameter file (as `tune --out` writes), applied" + where + " before --set (repeatable)")
      ->check(CLI::ExistingFile);
  app.add_option("--set", a.sets,
                 "override a parameter" + where + ": NAME=VALUE or SUBSYSTEM/NAME=VALUE (repeatable)");
}

std::vector<std::string> split_top_level(const std::string& text, const std::string& separators) {
  std::vector<std::string> out;
  std::string piece;
  int depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && separators.find(c) != std::string::npos) {
      if (!trim(piece).empty()) out.push_back(trim(piece));
      piece.clear();
    } else {
      piece += c;
    }
  }
  if (!trim(piece).empty()) out.push_back(trim(piece));
  return out;
}

double parse_constant(const std::string& text, const std::string& option, const std::string& whole) {
  try {
    double v = evaluate_expression(text, NameLookup{});
    if (!std::isfinite(v)) throw option_error(option, whole, "'" + text + "' is not a finite number");
    return v;
  } catch (const ParamError& e) {
    throw option_error(option, whole, e.what());
  }
}

VarySpec parse_vary(const std::string& text) {
  const std::string option = "--vary", form = "NAME=LO:HI[:START]";
  auto [name, range] = name_and_value(text, option, form);
  std::vector<std::string> parts;
  size_t from = 0;
  for (size_t colon; (colon = range.find(':', from)) != std::string::npos; from = colon + 1)
    parts.push_back(trim(range.substr(from, colon - from)));
  parts.push_back(trim(range.substr(from)));
  if (parts.size() < 2 || parts.size() > 3) throw option_error(option, text, "expected " + form);
  for (const auto& p : parts)
    if (p.empty()) throw option_error(option, text, "expected " + form);
  VarySpec v;
  v.name = name;
  v.lower = parse_constant(parts[0], option, text);
  v.upper = parse_constant(parts[1], option, text);
  if (!(v.lower < v.upper)) throw option_error(option, text, "LO must be less than HI");
  // The tuner scales by HI - LO and starts at the middle: both must stay finite.
  if (!std::isfinite(v.upper - v.lower)) throw option_error(option, text, "HI - LO overflows (the range is wider than 1.8e308)");
  if (parts.size() == 3) {
    v.start = parse_constant(parts[2], option, text);
    if (*v.start < v.lower || *v.start > v.upper) throw option_error(option, text, "START must lie in [LO, HI]");
  }
  return v;
}

GridAxis parse_grid(const std::string& text) {
  const std::string option = "--grid";
  auto [name, list] = name_and_value(text, option, "NAME=V1,V2,...");
  GridAxis axis{name, split_top_level(list, ",")};
  if (axis.values.empty()) throw option_error(option, text, "expected NAME=V1,V2,...");
  for (const auto& v : axis.values) {
    try {
      expression_names(v);  // syntax only: values may name other parameters
    } catch (const ParamError& e) {
      throw option_error(option, text, e.what());
    }
  }
  return axis;
}

Distribution parse_distribution(const std::string& text) {
  const std::string option = "--dist", form = "NAME=normal(MU,SIGMA) or NAME=uniform(LO,HI)";
  auto [name, spec] = name_and_value(text, option, form);
  auto open = spec.find('(');
  if (open == std::string::npos || spec.back() != ')') throw option_error(option, text, "expected " + form);
  std::string kind = trim(spec.substr(0, open));
  std::vector<std::string> args = split_top_level(spec.substr(open + 1, spec.size() - open - 2), ",");
  Distribution d;
  d.name = name;
  if (kind == "normal") d.kind = Distribution::Kind::Normal;
  else if (kind == "uniform") d.kind = Distribution::Kind::Uniform;
  else throw option_error(option, text, "unknown distribution '" + kind + "' (normal, uniform)");
  if (args.size() != 2) throw option_error(option, text, kind + " takes two numbers: " + form);
  d.a = parse_constant(args[0], option, text);
  d.b = parse_constant(args[1], option, text);
  if (d.kind == Distribution::Kind::Normal && d.b < 0) throw option_error(option, text, "SIGMA must be >= 0");
  if (d.kind == Distribution::Kind::Uniform && !(d.a < d.b)) throw option_error(option, text, "LO must be less than HI");
  // Samples are LO + (HI - LO) u and MU + SIGMA z with |z| < 40: none may overflow.
  if (d.kind == Distribution::Kind::Uniform && !std::isfinite(d.b - d.a))
    throw option_error(option, text, "HI - LO overflows (the range is wider than 1.8e308)");
  if (d.kind == Distribution::Kind::Normal && !std::isfinite(std::abs(d.a) + 40 * d.b))
    throw option_error(option, text, "MU + 40 SIGMA overflows: samples would be infinite");
  return d;
}

ExperimentSpec parse_experiment(const std::string& text, const std::vector<std::string>& extra_keys) {
  const std::string option = "--experiment";
  ExperimentSpec e;
  e.text = trim(text);
  std::vector<std::string> keys{"diagram", "objective", "weight", "t-end", "error"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  const std::string key_list = join(keys, ", ");
  std::vector<std::string> items = split_top_level(text, ";,");
  if (items.empty()) throw option_error(option, text, "empty experiment (give NAME=VALUE items separated by ';')");
  for (const auto& item : items) {
    auto eq = item.find('='), colon = item.find(':');
    if (eq != std::string::npos && (colon == std::string::npos || eq < colon)) {
      auto [name, value] = name_and_value(item, option, "NAME=VALUE");
      e.overrides.emplace_back(name, value);
      continue;
    }
    if (colon == std::string::npos)
      throw option_error(option, text, "'" + item + "' is neither NAME=VALUE nor KEY:VALUE (" + key_list + ")");
    std::string key = trim(item.substr(0, colon)), value = trim(item.substr(colon + 1));
    if (value.empty()) throw option_error(option, text, "'" + key + ":' needs a value");
    if (key == "diagram") e.diagram = value;
    else if (key == "objective") e.objective = value;
    else if (key == "error") e.error = value;
    else if (key == "weight") {
      e.weight = parse_constant(value, option, text);
      if (*e.weight < 0) throw option_error(option, text, "weight must be >= 0");
    } else if (key == "t-end") {
      e.t_end = parse_constant(value, option, text);
    } else if (std::find(extra_keys.begin(), extra_keys.end(), key) != extra_keys.end()) {
      e.extras.emplace_back(key, value);
    } else {
      throw option_error(option, text, "unknown key '" + key + "' (" + key_list + ")");
    }
  }
  return e;
}

std::vector<VarySpec> parse_varies(const std::vector<std::string>& texts) {
  if (texts.empty()) throw InputError("--vary: give at least one parameter to tune, as NAME=LO:HI[:START]");
  std::vector<VarySpec> vary;
  for (const auto& text : texts) {
    vary.push_back(parse_vary(text));
    for (size_t i = 0; i + 1 < vary.size(); ++i)
      if (vary[i].name == vary.back().name)
        throw InputError("--vary '" + text + "': " + vary.back().name + " is varied twice");
  }
  return vary;
}

std::shared_ptr<const DiagramTemplate> TemplateCache::get(const std::string& path) {
  auto& t = templates_[path];
  if (!t) t = DiagramTemplate::load(path, base_);
  return t;
}

void require_parameter(const DiagramTemplate& diagram, const std::string& name, const std::string& option,
                       const std::string& text) {
  if (std::string why = diagram.unknown_parameter_reason(name); !why.empty())
    throw option_error(option, text, diagram.file() + ": " + why);
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) != 0; }

int terminal_columns() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 20) return w.ws_col;
  return 80;
}

}  // namespace blocksim::cli
