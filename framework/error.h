// Error types of the engine. Every error the user can cause carries enough context
// to be printed as `FILE:LINE: error: MESSAGE` (exit 2); solver failures exit 3;
// I/O and external-tool failures exit 4 (tools/cli/exit_codes.h maps them).
#pragma once

#include <stdexcept>
#include <string>

namespace blocksim {

// Where a diagram element came from; line 0 means "no particular line".
struct SourceLocation {
  std::string file;
  int line = 0;

  std::string prefix() const;  // "FILE:LINE: " or "FILE: " or ""
};

// Bad input: XML, parameters, command line. Exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& message);
  explicit InputError(const std::string& message) : InputError(SourceLocation{}, message) {}
  const std::string& message() const { return message_; }
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// Thrown by a block's constructor or the parameter layer when one parameter is wrong.
// The loader turns it into an InputError naming the file, line and block path.
class ParamError : public std::runtime_error {
 public:
  ParamError(std::string param, const std::string& message, std::string unknown_name = "")
      : std::runtime_error(message), param_(std::move(param)), unknown_name_(std::move(unknown_name)) {}
  const std::string& param() const { return param_; }
  // The name an expression used and no scope defines ("" for another error): whoever
  // knows the names in scope adds "did you mean" (ParameterScope::did_you_mean).
  const std::string& unknown_name() const { return unknown_name_; }

 private:
  std::string param_;
  std::string unknown_name_;
};

// The integration failed (solver flag, non-finite value, ...). Exit code 3.
class SolverError : public std::runtime_error {
 public:
  SolverError(double time, const std::string& message)
      : std::runtime_error(message), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

// A file could not be read or written (permissions, a full disk, a rename that
// failed) or an external tool (gnuplot) is missing or failed. Exit code 4: the
// input may be fine, the machine is not.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace blocksim
