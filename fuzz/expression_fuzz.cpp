// libFuzzer target: parameter expressions (muparser behind expression.h) over a few
// names, as the loader evaluates them. Syntax errors and unknown names are ParamError;
// anything else escaping, a crash or a sanitizer report is a finding.
#include <cstdint>

#include "fuzz/fuzz_targets.h"
#include <string>

#include "framework/error.h"
#include "framework/expression.h"

int blocksim::fuzzing::expression_input(const uint8_t* data, size_t size) {
  using namespace blocksim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const NameLookup lookup = [](const std::string& name) -> std::optional<double> {
    if (name == "a") return 2.0;
    if (name == "b") return -0.5;
    if (name == "tiny") return 1e-300;
    return std::nullopt;
  };
  try {
    expression_names(text);
    evaluate_expressions(text, lookup);
  } catch (const ParamError&) {
  }
  return 0;
}
