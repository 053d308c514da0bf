#include "blocks/math/scalar_function.h"

#include <cmath>

#include "framework/error.h"

namespace blocksim::blocks {
namespace {

constexpr double kLn10 = 2.302585092994046;

// Quotients of mod (floor) and rem (trunc); the block holds them as modes.
double mod_value(double a, double b) { return b == 0 ? NAN : a - std::floor(a / b) * b; }
double rem_value(double a, double b) { return b == 0 ? NAN : std::fmod(a, b); }

}  // namespace

const std::vector<ScalarFunction>& math_functions() {
  static const std::vector<ScalarFunction> table{
      {"exp", 1, [](double a, double) { return std::exp(a); },
       [](double, double, double f, double& da, double&) { da = f; }, "any u"},
      {"log", 1, [](double a, double) { return a > 0 ? std::log(a) : NAN; },
       [](double a, double, double, double& da, double&) { da = 1 / a; }, "u > 0"},
      {"log10", 1, [](double a, double) { return a > 0 ? std::log10(a) : NAN; },
       [](double a, double, double, double& da, double&) { da = 1 / (a * kLn10); }, "u > 0"},
      {"sqrt", 1, [](double a, double) { return a >= 0 ? std::sqrt(a) : NAN; },
       [](double, double, double f, double& da, double&) { da = 0.5 / f; }, "u >= 0"},
      {"square", 1, [](double a, double) { return a * a; },
       [](double a, double, double, double& da, double&) { da = 2 * a; }, "any u"},
      {"reciprocal", 1, [](double a, double) { return a != 0 ? 1 / a : NAN; },
       [](double a, double, double, double& da, double&) { da = -1 / (a * a); }, "u != 0"},
      {"pow", 2, [](double a, double b) { return std::pow(a, b); },
       [](double a, double b, double f, double& da, double& db) {
         da = b * std::pow(a, b - 1);
         db = a > 0 ? std::log(a) * f : 0.0;
       },
       "u1 > 0, or u1 < 0 with a whole u2, or u1 = 0 with u2 > 0"},
      {"hypot", 2, [](double a, double b) { return std::hypot(a, b); },
       [](double a, double b, double f, double& da, double& db) {
         da = f > 0 ? a / f : 0.0;
         db = f > 0 ? b / f : 0.0;
       },
       "any u1, u2"},
      {"mod", 2, mod_value, nullptr, "u2 != 0; u1 - floor(u1/u2) u2, the sign of u2"},
      {"rem", 2, rem_value, nullptr, "u2 != 0; u1 - trunc(u1/u2) u2, the sign of u1"},
  };
  return table;
}

const std::vector<ScalarFunction>& trigonometric_functions() {
  static const std::vector<ScalarFunction> table{
      {"sin", 1, [](double a, double) { return std::sin(a); },
       [](double a, double, double, double& da, double&) { da = std::cos(a); }, "any u [rad]"},
      {"cos", 1, [](double a, double) { return std::cos(a); },
       [](double a, double, double, double& da, double&) { da = -std::sin(a); }, "any u [rad]"},
      {"tan", 1, [](double a, double) { return std::tan(a); },
       [](double, double, double f, double& da, double&) { da = 1 + f * f; }, "cos u != 0"},
      {"asin", 1, [](double a, double) { return std::abs(a) <= 1 ? std::asin(a) : NAN; },
       [](double a, double, double, double& da, double&) { da = 1 / std::sqrt(1 - a * a); }, "|u| <= 1"},
      {"acos", 1, [](double a, double) { return std::abs(a) <= 1 ? std::acos(a) : NAN; },
       [](double a, double, double, double& da, double&) { da = -1 / std::sqrt(1 - a * a); }, "|u| <= 1"},
      {"atan", 1, [](double a, double) { return std::atan(a); },
       [](double a, double, double, double& da, double&) { da = 1 / (1 + a * a); }, "any u"},
      {"atan2", 2, [](double a, double b) { return std::atan2(a, b); },
       [](double a, double b, double, double& da, double& db) {
         const double r2 = a * a + b * b;
         da = r2 > 0 ? b / r2 : 0.0;
         db = r2 > 0 ? -a / r2 : 0.0;
       },
       "any u1 (y), u2 (x); the angle of (u2, u1) in [-pi, pi]"},
      {"sinh", 1, [](double a, double) { return std::sinh(a); },
       [](double a, double, double, double& da, double&) { da = std::cosh(a); }, "any u"},
      {"cosh", 1, [](double a, double) { return std::cosh(a); },
       [](double a, double, double, double& da, double&) { da = std::sinh(a); }, "any u"},
      {"tanh", 1, [](double a, double) { return std::tanh(a); },
       [](double, double, double f, double& da, double&) { da = 1 - f * f; }, "any u"},
      {"asinh", 1, [](double a, double) { return std::asinh(a); },
       [](double a, double, double, double& da, double&) { da = 1 / std::sqrt(a * a + 1); }, "any u"},
      {"acosh", 1, [](double a, double) { return a >= 1 ? std::acosh(a) : NAN; },
       [](double a, double, double, double& da, double&) { da = 1 / std::sqrt(a * a - 1); }, "u >= 1"},
      {"atanh", 1, [](double a, double) { return std::abs(a) < 1 ? std::atanh(a) : NAN; },
       [](double a, double, double, double& da, double&) { da = 1 / (1 - a * a); }, "|u| < 1"},
  };
  return table;
}

const ScalarFunction& find_function(const std::vector<ScalarFunction>& table, const std::string& name,
                                    const std::string& param) {
  for (const auto& f : table)
    if (name == f.name) return f;
  std::string list;
  for (const auto& f : table) list += (list.empty() ? "" : ", ") + std::string(f.name);
  throw ParamError(param, "parameter '" + param + "': unknown function '" + name + "' (functions: " + list + ")");
}

std::string function_choices(const std::vector<ScalarFunction>& table) {
  std::string s;
  for (const auto& f : table) s += (s.empty() ? "" : "; ") + std::string(f.name) + " (" + f.domain + ")";
  return s;
}

}  // namespace blocksim::blocks
