// The exit codes of `blocksim` (README "Exit codes"), and the one place where an
// error that ends a command becomes one.
#pragma once

#include <functional>

namespace blocksim::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 2,       // XML, parameters, command line (InputError, CLI11's errors)
  kExitSolverFailure = 3,  // the integration failed (SolverError, a run that stopped early)
  kExitIoFailure = 4,      // a file not writable, a full disk, gnuplot missing or failing (IoError)
  // 130 (SIGINT) and 143 (SIGTERM): 128 + the signal that stopped it (tools/cli/interrupts.h)
};

// action()'s exit code; an exception escaping it is printed on stderr ("FILE:LINE:
// error: ..." for bad input) and mapped to its code.
int run_reporting_errors(const std::function<int()>& action);

}  // namespace blocksim::cli
