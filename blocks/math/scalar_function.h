// The scalar functions MathFunction and Trigonometric apply elementwise: each one's
// value, its partial derivatives and its domain, side by side (so a function and
// its derivative cannot drift apart). Outside the domain the value is NaN (or inf),
// which stops a run with "non-finite output 'block.y'"; each block's doc names the
// domains.
#pragma once

#include <string>
#include <vector>

namespace blocksim::blocks {

struct ScalarFunction {
  const char* name;
  int arity;  // 1: f(u), 2: f(u1, u2)
  double (*value)(double a, double b);
  // d f/d a and d f/d b at (a, b), given f = value(a, b).
  void (*partials)(double a, double b, double f, double& df_da, double& df_db);
  const char* domain;  // for the doc: "u > 0"
};

const std::vector<ScalarFunction>& math_functions();  // exp, log, ..., pow, hypot, mod, rem
const std::vector<ScalarFunction>& trigonometric_functions();  // sin, ..., atan2, ..., atanh

// The function called `name` in `table`; ParamError naming `param` with the choices if none.
const ScalarFunction& find_function(const std::vector<ScalarFunction>& table, const std::string& name,
                                    const std::string& param);
// "exp (any u), log (u > 0), ...": the choices and their domains, for parameter docs.
std::string function_choices(const std::vector<ScalarFunction>& table);

}  // namespace blocksim::blocks
