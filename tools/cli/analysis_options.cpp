#include "tools/cli/analysis_options.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "framework/io/parameter_file.h"
#include "framework/model/compiled_model.h"
#include "framework/solvers/solver_choices.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

void add_operating_point_options(CLI::App& app, AnalysisArgs& args) {
  app.add_option("diagram", args.diagram, "diagram XML file")->required()->check(CLI::ExistingFile);
  app.add_option("--params", args.params, "parameter file applied before --set (repeatable)")->check(CLI::ExistingFile);
  app.add_option("--set", args.sets, "override a parameter: NAME=VALUE or SUBSYSTEM/NAME=VALUE (repeatable)");
  app.add_option("--initial", args.initial, "operating-point file (as `trim --out` writes): states by name")
      ->check(CLI::ExistingFile);
  app.add_option("--at-time", args.at_time, "simulate to this time [s] first and take the state there");
  app.add_option("--jacobian", args.jacobian,
                 "auto (analytic when every block that matters has partials, else central differences) | "
                 "analytic | fd")
      ->check(CLI::IsMember(choice_names<JacobianKind>()));
}

void add_analysis_point_options(CLI::App& app, AnalysisArgs& args) {
  app.add_option("--input", args.points.inputs, "analysis input: a perturbation added to this signal (repeatable)");
  app.add_option("--output", args.points.outputs, "analysis output: this signal measured (repeatable)");
  app.add_option("--open", args.points.openings,
                 "open the loop at this signal (its consumers read a free input); alone: the loop transfer "
                 "L = -y/u there (repeatable)");
}

LoadedDiagram load_for_analysis(const AnalysisArgs& args) {
  return load_diagram(args.diagram, override_options(args.params, args.sets));
}

analysis::OperatingPoint operating_point(const AnalysisArgs& args) {
  LoadedDiagram loaded = load_for_analysis(args);
  if (!args.initial.empty()) loaded.simulation.initial_values = read_parameter_file(args.initial).states;
  if (args.at_time) {
    auto model = compile(std::move(loaded.diagram));
    return analysis::snapshot(*model, loaded.simulation, *args.at_time);
  }
  return {loaded.simulation.t0, loaded.simulation.initial_values};
}

analysis::LinearModel linearize_from(const AnalysisArgs& args) {
  const analysis::OperatingPoint op = operating_point(args);
  analysis::LinearizeOptions options{args.points, args.jacobian};
  return analysis::linearize(std::move(load_for_analysis(args).diagram), op, options);
}

nlohmann::json json_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

std::string complex_text(std::complex<double> z) {
  std::ostringstream s;
  s << std::setprecision(6) << z.real();
  if (std::abs(z.imag()) > 1e-12 * std::max(1.0, std::abs(z.real()))) s << " +- " << std::abs(z.imag()) << "j";
  return s.str();
}

void print_linear_summary(std::ostream& out, const analysis::LinearModel& m) {
  out << "linearised at t = " << m.time << " s: " << m.states.size() << " states, " << m.inputs.size()
      << " inputs, " << m.outputs.size() << " outputs; Jacobian " << m.method
      << (m.method_reason.empty() ? "" : " (" + m.method_reason + ")") << "\n";
  out << "modes of hybrid blocks: as at the operating point; discrete blocks: held (no sensitivity)\n";
  if (!m.constant_history_blocks.empty()) {
    out << "history blocks: constant, at their initial value (no past outside a run, no e^(-s tau)):";
    for (const std::string& path : m.constant_history_blocks) out << " " << path;
    out << "\n";
  }
  if (m.loop_transfer) out << "loop transfer L = -y/u at the opening (negative feedback)\n";
  auto list = [&](const std::vector<std::complex<double>>& values) {
    std::string text;
    for (size_t k = 0; k < values.size(); ++k) {
      // A complex pair is printed once.
      if (values[k].imag() < 0) continue;
      text += (text.empty() ? "" : ", ") + complex_text(values[k]);
    }
    return text.empty() ? std::string("none") : text;
  };
  out << "poles: " << list(analysis::poles(m)) << "\n";
  const Eigen::MatrixXd dc = analysis::dc_gain(m);
  for (size_t i = 0; i < m.outputs.size(); ++i)
    for (size_t j = 0; j < m.inputs.size(); ++j) {
      out << m.outputs[i].name << "/" << m.inputs[j].name << ": zeros " << list(analysis::zeros(m, int(i), int(j)))
          << "; DC gain " << dc(i, j) << "\n";
    }
}

}  // namespace blocksim::cli
