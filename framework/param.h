// Block parameters: the schema a block type declares (name, kind, unit, default,
// validity check, one-line doc) and the resolved values its constructor reads.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace blocksim {

enum class ParamKind {
  Scalar,   // one finite real, an expression over diagram parameters
  Integer,  // a whole number, an expression
  Vector,   // comma-separated expressions: "1, 2*a, 3"
  Bool,     // true/false/1/0/on/off
  Text,     // taken literally (signs "+-", an Fcn expression, a mode name)
};

const char* to_string(ParamKind kind);

struct ParamValue {
  ParamKind kind = ParamKind::Scalar;
  double scalar = 0.0;
  std::vector<double> vector;
  std::string text;
  bool flag = false;
  // An expression Text (ParamSchema::expression_of): the values of the parameters in
  // scope that it names, resolved when it was bound.
  std::map<std::string, double> scope_values;
};

// True for the names an expression Text's block defines itself (Fcn's inputs).
using OwnNames = std::function<bool(const std::string& name)>;

// Returns the empty string when the value is acceptable, else why not.
using ParamCheck = std::function<std::string(const ParamValue&)>;

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::Scalar;
  std::string unit;                   // "-" for dimensionless
  std::optional<std::string> default_text;  // empty optional: the parameter is required
  ParamCheck check;                   // may be empty
  std::string doc;
  bool allow_infinite = false;        // +-inf accepted (an absent limit); NaN never
  OwnNames own_names = {};            // set: a Text that is an expression over its scope
  bool file_path = false;             // a Text naming a file, relative to its diagram file
  std::string sets_port_count;        // "inputs" / "outputs": its value sets how many the block has
};

// What a block type declares in its static `declare_params(ParamSchema&)`.
class ParamSchema {
 public:
  ParamSchema& scalar(std::string name, std::string unit, std::optional<std::string> def,
                      std::string doc, ParamCheck check = {});
  ParamSchema& integer(std::string name, std::optional<std::string> def, std::string doc,
                       ParamCheck check = {});
  ParamSchema& vector(std::string name, std::string unit, std::optional<std::string> def,
                      std::string doc, ParamCheck check = {});
  ParamSchema& flag(std::string name, bool def, std::string doc);
  ParamSchema& text(std::string name, std::optional<std::string> def, std::string doc,
                    ParamCheck check = {});

  // Applies to the parameter declared last: `s.scalar("upper", ...).allow_infinite();`
  ParamSchema& allow_infinite();
  // Applies to the Text parameter declared last: it is an expression the block
  // compiles itself, over its own names (those `own` accepts) and the parameters in
  // the enclosing scopes, which are resolved when the block is bound (an unknown name
  // is an error then) and handed over in ParamValue::scope_values.
  ParamSchema& expression_of(OwnNames own);
  // Applies to the Text parameter declared last: it names a file. The XML loader
  // resolves a relative path against the directory of the file the block is written
  // in (as it does <include>), so a diagram finds its data wherever it is run from;
  // an empty text stays empty (no file).
  ParamSchema& file_path();
  // Applies to the parameter declared last: its value sets how many `ports` ("inputs"
  // or "outputs") the block has (a Sum's signs, a Mux's inputs), so that a message
  // about a port that does not exist or is not connected can say which parameter to
  // change.
  ParamSchema& sets_port_count(std::string ports);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;

 private:
  ParamSchema& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

// Resolved, checked values handed to a block's constructor.
class Params {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }

  double scalar(const std::string& name) const;
  int integer(const std::string& name) const;
  const std::vector<double>& vector(const std::string& name) const;
  bool flag(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  // The scope's values an expression Text names (ParamSchema::expression_of).
  const std::map<std::string, double>& scope_values(const std::string& name) const;

  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  const ParamValue& get(const std::string& name, ParamKind kind) const;
  std::map<std::string, ParamValue> values_;
};

namespace limits {
// Ports of one block (a Mux's inputs, a Sum's signs): each is a wire the compiler
// sorts and a name the loader resolves; 10,000 is far beyond a drawn block and keeps
// a block's set-up well under a second (docs/reliability.md).
inline constexpr int kMaxPorts = 10000;
// A discrete block's sample time [s]: below 1 ns the hits of a run of seconds outgrow
// any budget, above 1e9 s (30 years) no run sees a second hit.
inline constexpr double kMinSampleTime = 1e-9, kMaxSampleTime = 1e9;
}  // namespace limits

// Ready-made checks; they compose with `all_of`.
namespace checks {
ParamCheck positive();
ParamCheck nonnegative();
ParamCheck in_range(double lo, double hi);  // closed interval
ParamCheck greater_than(double lo);
ParamCheck not_empty();                     // vector or text
ParamCheck chars_in(std::string allowed);   // text made only of these characters
ParamCheck one_of(std::vector<std::string> choices);
ParamCheck all_of(std::vector<ParamCheck> parts);
// A number of ports in [lo, limits::kMaxPorts]: an integer's value, a text's length
// (one character per port, as a Sum's signs).
ParamCheck port_count(int lo = 1);
}  // namespace checks

}  // namespace blocksim
