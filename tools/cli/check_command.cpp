// blocksim check DIAGRAM.xml: validate and show what the engine will execute.
#include <iostream>
#include <sstream>

#include "framework/analysis/linearizer.h"
#include "framework/io/diagram_graph.h"
#include "framework/jacobian/analytic_jacobian.h"
#include "framework/model/compiled_model.h"
#include "framework/error.h"
#include "framework/simulation/model_dae.h"
#include "framework/loader/xml_loader.h"
#include "tools/cli/commands.h"
#include "tools/cli/run_support.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

namespace {
struct CheckArgs {
  DiagramArgs input;
  bool quiet = false;
};

// Only for a diagram that has them: the output of the others stays as it was.
void print_conditionals(std::ostream& out, const CompiledModel& model, const DiagramOutline& outline) {
  if (model.num_conditionals() == 0) return;
  out << "conditional subsystems: " << model.num_conditionals() << "\n";
  for (int k = 0; k < model.num_conditionals(); ++k) {
    const ConditionalGroup& g = model.conditional(k);
    std::string label;
    for (const auto& s : outline.subsystems)
      if (s.path == g.path) label = conditional_label(s.conditional);
    const int members = g.end - g.control - 1;
    out << "  " << g.path << ": " << label << ", " << members << (members == 1 ? " block" : " blocks") << "\n";
  }
}

int check(const CheckArgs& a) {
  std::ostream& out = report_stream(a.quiet);
  LoadedDiagram loaded = load_diagram(a.input.diagram, a.input.load_options());
  out << loaded.file << ": diagram '" << loaded.diagram.name() << "', " << loaded.diagram.blocks().size()
            << " blocks, " << loaded.diagram.connections().size() << " connections\n";
  auto model = compile(std::move(loaded.diagram));  // throws for bad connections and widths
  // Throws for a solver that cannot run this model (cvode or rk4 with loops).
  const std::string method(name_of(solver_method_for(*model, loaded.simulation.solver)));
  out << "parameters:\n";
  for (const auto& p : loaded.parameters) {
    std::ostringstream value;
    value << p.value;
    // The expression only when it says more than the value ("pi*d^2/4", not "2").
    out << "  " << p.name << " = " << value.str() << (p.unit.empty() ? "" : " [" + p.unit + "]")
              << (p.text != value.str() ? "   (" + p.text + ")" : "") << "\n";
  }
  out << "execution order:\n";
  int i = 0;
  for (const auto& name : model->execution_order()) out << "  " << ++i << ". " << name << "\n";
  out << "states: " << model->num_states() << "\n";
  // check solves nothing: with algebraic loops, x0 is from their initial guesses.
  const bool unsolved = model->num_algebraic() > 0;
  auto x0 = model->initial_states(loaded.simulation.t0, /*solve_loops=*/false);
  for (int s = 0; s < model->num_states(); ++s)
    out << "  " << model->state_names()[s] << "  x0 = " << x0[s] << (unsolved ? " (loops unsolved)" : "")
              << "  nominal " << model->state_nominals()[s] << "\n";
  const auto& loops = model->algebraic_loops();
  if (loops.empty()) out << "algebraic loops: none\n";
  else out << "algebraic loops: " << loops.size() << " (solved with IDA)\n";
  for (size_t k = 0; k < loops.size(); ++k) {
    const AlgebraicLoop& l = loops[k];
    out << "  loop " << k + 1 << ": ";
    for (size_t p = 0; p < l.ports.size(); ++p) out << (p ? ", " : "") << l.ports[p];
    out << "\n    tearing: ";
    for (size_t p = 0; p < l.tearing.size(); ++p) out << (p ? ", " : "") << l.tearing[p];
    out << " (" << l.unknowns << (l.unknowns == 1 ? " unknown" : " unknowns") << ")\n    solver: " << method
              << "\n";
  }
  // What --jacobian auto will take, and why not analytic.
  const std::string why = AnalyticJacobian::unavailable_reason(*model);
  out << "analytic Jacobian: " << (why.empty() ? "available" : "none, " + why) << "\n";
  const std::string why_linear = analysis::analytic_linearization_unavailable(*model);
  out << "linearisation (blocksim linearize): "
            << (why_linear.empty() ? "analytic at any analysis point" : "central differences, " + why_linear) << "\n";
  // Events and discrete time: the surfaces the solver locates, and the sample rates.
  const int nz = model->num_zero_crossings();
  out << "zero crossings: " << nz << (nz == 1 ? " surface" : " surfaces") << "\n";
  for (int z = 0; z < nz;) {
    const int b = model->zero_crossing_block(z);
    out << "  " << model->block_path(b) << ":";
    for (; z < nz && model->zero_crossing_block(z) == b; ++z)
      out << " " << model->zero_crossing_name(z);
    out << "\n";
  }
  print_conditionals(out, *model, loaded.outline);
  const auto& rates = model->sample_rates();
  out << "sample rates: " << (rates.empty() ? "none (continuous)" : std::to_string(rates.size())) << "\n";
  for (const auto& rate : rates) {
    out << "  Ts " << rate.period << " s";
    if (rate.offset != 0) out << ", offset " << rate.offset << " s";
    out << ":";
    for (int b : rate.blocks) out << " " << model->block_path(b);
    out << "\n";
  }
  out << "logged: ";
  for (size_t c = 0; c < model->log_columns().size(); ++c) out << (c ? ", " : "") << model->log_columns()[c];
  out << "\nsolver: " << method << ", rtol " << loaded.simulation.solver.rtol
            << ", t_end " << loaded.simulation.t_end << " s\nok\n";
  return 0;
}
}  // namespace

Action add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand("check", "validate a diagram; print execution order, states and loops");
  add_diagram_options(*sub, args->input);
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success: the exit code says whether the diagram is valid");
  return [args]() { return check(*args); };
}

}  // namespace blocksim::cli
