// blocksim trim DIAGRAM [--fix STATE=VALUE] [--free SIGNAL] [--zero STATE]: an
// equilibrium (the chosen state derivatives zero) by least squares, from the
// diagram's initial state, an --initial file or a snapshot at --at-time; written as
// an operating-point file that `run --initial` and `linearize --initial` read.
#include <algorithm>
#include <iomanip>
#include <iostream>

#include "framework/analysis/linearizer.h"
#include "framework/analysis/trim.h"
#include "framework/error.h"
#include "framework/io/parameter_file.h"
#include "framework/model/compiled_model.h"
#include "tools/cli/analysis_options.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_support.h"

namespace blocksim::cli {

namespace {

struct TrimArgs {
  AnalysisArgs analysis;
  std::vector<std::string> fix, free, zero;
  double tolerance = 1e-10;
  int max_iterations = 200;
  std::string out;
  bool quiet = false;
};

std::vector<StateValue> parse_fixed(const std::vector<std::string>& fix) {
  std::vector<StateValue> out;
  for (const auto& [name, text] : parse_sets(fix)) {
    const auto values = parse_number_list(text, "--fix " + name);
    if (values.size() != 1) throw InputError("--fix " + name + ": expected one number, got '" + text + "'");
    out.push_back({name, values.front(), {}});
  }
  return out;
}

// The state units, for the file (a compile of the diagram as loaded).
std::vector<std::string> units_of(const AnalysisArgs& args, const std::vector<StateValue>& states) {
  auto model = compile(std::move(load_for_analysis(args).diagram));
  const auto units = analysis::state_units(*model);
  std::vector<std::string> out;
  for (const auto& s : states) {
    const auto& names = model->state_names();
    const auto it = std::find(names.begin(), names.end(), s.name);
    out.push_back(it == names.end() ? "" : units[static_cast<size_t>(it - names.begin())]);
  }
  return out;
}

int run_trim(const TrimArgs& a) {
  analysis::TrimSpec spec;
  spec.start = operating_point(a.analysis);
  spec.fixed = parse_fixed(a.fix);
  spec.free_inputs = a.free;
  spec.zero = a.zero;
  spec.jacobian = a.analysis.jacobian;
  spec.tolerance = a.tolerance;
  spec.max_iterations = a.max_iterations;
  const analysis::TrimResult r = analysis::trim(std::move(load_for_analysis(a.analysis).diagram), spec);
  if (!a.quiet || !r.converged) {
    std::cout << std::setprecision(8) << "trim " << (r.converged ? "converged" : "did NOT converge") << " in "
              << r.iterations << " iterations: max |dx/dt|/nominal = " << r.residual << " (Jacobian " << r.method
              << ")\n";
    for (const auto& s : r.point.states) std::cout << "  " << s.name << " = " << s.value << "\n";
    for (const auto& [name, value] : r.inputs) std::cout << "  input at " << name << ": " << value << "\n";
  }
  if (!r.converged) {
    std::cerr << a.analysis.diagram << ": error: trim did not converge (residual " << r.residual
              << "); no operating point written\n";
    return 3;
  }
  const std::string out = a.out.empty() ? default_output_path(a.analysis.diagram, "_op.xml") : a.out;
  ParameterFile file;
  file.diagram = a.analysis.diagram;
  file.doc = "operating point by blocksim trim";
  file.states = r.point.states;
  file.state_units = units_of(a.analysis, file.states);
  file.operating_point = {{"time", format_number(r.point.time)},
                          {"method", "trim"},
                          {"residual", format_number(r.residual)}};
  std::string inputs;
  for (const auto& [name, value] : r.inputs) inputs += (inputs.empty() ? "" : ";") + name + "=" + format_number(value);
  if (!inputs.empty()) file.operating_point.emplace_back("free_inputs", inputs);
  write_parameter_file(out, file);
  if (!a.quiet) std::cout << "operating point -> " << out << "\n";
  return 0;
}

}  // namespace

Action add_trim_command(CLI::App& app) {
  auto args = std::make_shared<TrimArgs>();
  CLI::App* sub = app.add_subcommand("trim", "find an operating point (equilibrium) and write it for run --initial");
  add_operating_point_options(*sub, args->analysis);
  sub->add_option("--fix", args->fix, "hold a state: STATE=VALUE, e.g. plant/piston.x=0.3 (repeatable)");
  sub->add_option("--free", args->free, "a free input added at this signal, solved for (repeatable)");
  sub->add_option("--zero", args->zero, "a state whose derivative must vanish (repeatable; default: every state)");
  sub->add_option("--tolerance", args->tolerance, "max |dx/dt|/nominal at convergence (default 1e-10)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-iterations", args->max_iterations, "Levenberg-Marquardt iterations (default 200)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", args->out, "operating-point file (default out/<diagram>_op.xml)");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  return [args]() { return run_trim(*args); };
}

}  // namespace blocksim::cli
