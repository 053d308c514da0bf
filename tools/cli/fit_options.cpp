#include "tools/cli/fit_options.h"

#include <cmath>

#include "framework/error.h"
#include "framework/text.h"
#include "tools/cli/tuning_options.h"
#include "tools/cli/option_error.h"

namespace blocksim::cli {

namespace {

double positive(const std::string& value, const std::string& what, const std::string& option,
                const std::string& text) {
  double v = parse_constant(value, option, text);
  if (!(v > 0)) throw option_error(option, text, what + " must be positive");
  return v;
}

}  // namespace

SignalMatch parse_match(const std::string& text, const std::string& option) {
  const std::string form = "SIGNAL=COLUMN[:NOISE] or SIGNAL=COLUMN:weight=W";
  auto eq = text.find('=');
  if (eq == std::string::npos) throw option_error(option, text, "expected " + form);
  SignalMatch m;
  m.signal = trim(text.substr(0, eq));
  std::string rest = trim(text.substr(eq + 1));
  auto colon = rest.find(':');
  m.column = trim(rest.substr(0, colon));
  if (m.signal.empty() || m.column.empty()) throw option_error(option, text, "expected " + form);
  if (colon == std::string::npos) return m;
  std::string level = trim(rest.substr(colon + 1));
  if (level.rfind("weight=", 0) == 0)
    m.sigma = 1.0 / positive(trim(level.substr(7)), "the weight", option, text);
  else
    m.sigma = positive(level, "the noise level", option, text);
  if (!std::isfinite(m.sigma)) throw option_error(option, text, "the weight is too small");
  return m;
}

std::vector<MetricTarget> parse_targets(const std::string& text, const std::string& option) {
  const std::string form = "KEY=VALUE[:SCALE], ...";
  std::vector<MetricTarget> targets;
  for (const auto& item : split_top_level(text, ",")) {
    auto eq = item.find('=');
    if (eq == std::string::npos) throw option_error(option, text, "'" + item + "': expected " + form);
    MetricTarget t;
    t.key = trim(item.substr(0, eq));
    try {
      metric_set_of_key(t.key);
    } catch (const InputError& e) {
      throw option_error(option, text, e.message());
    }
    std::string rest = trim(item.substr(eq + 1));
    auto colon = rest.find(':');
    if (trim(rest.substr(0, colon)).empty()) throw option_error(option, text, "'" + item + "': expected " + form);
    t.value = parse_constant(trim(rest.substr(0, colon)), option, text);
    t.scale = colon == std::string::npos ? (t.value == 0 ? 1.0 : std::abs(t.value))
                                         : positive(trim(rest.substr(colon + 1)), "the scale", option, text);
    for (const auto& other : targets)
      if (other.key == t.key) throw option_error(option, text, t.key + " is given twice");
    targets.push_back(t);
  }
  if (targets.empty()) throw option_error(option, text, "expected " + form);
  return targets;
}

}  // namespace blocksim::cli
