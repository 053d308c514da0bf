// Instruction counts for the benchmarks, from callgrind: a program runs itself (or
// any command) under `valgrind --tool=callgrind`, and `callgrind_annotate
// --inclusive=yes --tree=caller` gives the inclusive cost of every function and of
// every call edge into it. Instruction counts do not depend on the machine's load,
// so a ratio measured this way is reproducible where wall times are not.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace blocksim::bench {

// Inclusive instruction counts (Ir) of one callgrind profile.
class CallgrindProfile {
 public:
  // Parses the text `callgrind_annotate --inclusive=yes --tree=caller` printed.
  static CallgrindProfile parse(std::string_view annotate_output);
  // Runs `command` (a shell command line) under callgrind into `out_file`, then
  // callgrind_annotate on it. Throws std::runtime_error when either fails.
  static CallgrindProfile measure(const std::string& command, const std::string& out_file);

  // Sum of the inclusive costs of the functions whose name contains `needle`
  // (a function appears once, so a needle matching one function gives its cost).
  long long inclusive(std::string_view needle) const;
  // Inclusive cost of the calls from functions containing `caller` into functions
  // containing `callee`.
  long long calls(std::string_view caller, std::string_view callee) const;
  bool empty() const { return inclusive_.empty(); }

 private:
  std::map<std::string, long long> inclusive_;                       // per function
  std::map<std::pair<std::string, std::string>, long long> edges_;  // (caller, callee)
};

// Where one solve's instructions go, per solve (the profile's totals divided by the
// number of solves it ran).
struct SolveBreakdown {
  double total = 0;
  double rhs = 0;            // the right-hand side, without the Jacobian's difference quotients
  double surfaces = 0;       // zero-crossing functions, wherever evaluated
  double interpolation = 0;  // CVodeGetDky: output times, root checks, our own
  double rows = 0;           // recording the output rows
  double jacobian = 0;       // analytic, or difference quotients with their rhs calls
  double cvode = 0;          // CVODE's own work: steps, Newton, factorisations, root finding
  double rest = 0;           // total minus the above: events, restarts, setup
};

// What to look for in a profile: the names (substrings) of the solve's entry point
// and of the callbacks CVODE calls.
struct SolveSymbols {
  std::string solve;            // "blocksim::simulate("
  std::string rhs;              // the rhs callback CVODE calls
  std::string surfaces;         // the surfaces' evaluation, "" for none
  std::string surfaces_callback;  // the root callback CVODE calls, "" for none
  std::string rows;             // "" when recording is not a function of its own
  std::string ours;             // the program's own namespace ("blocksim::"), for its own CVodeGetDky calls
  std::vector<std::string> jacobians;  // Jacobian entry points (CVODE's DQ, ours)
};

SolveBreakdown breakdown(const CallgrindProfile& p, const SolveSymbols& s, int solves);

}  // namespace blocksim::bench
