// blocksim linearize DIAGRAM --input S --output S [--open S]: A, B, C, D at an
// operating point with the names and units of states, inputs and outputs; poles,
// zeros and DC gain printed; JSON and plain matrix files on request.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "framework/analysis/linear_model.h"
#include "framework/io/output_files.h"
#include "tools/cli/analysis_options.h"
#include "tools/cli/commands.h"

namespace blocksim::cli {

namespace {

struct LinearizeArgs {
  AnalysisArgs analysis;
  std::string json, matrices;
  bool quiet = false;
};

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(json_number(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json complex_json(const std::vector<std::complex<double>>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (auto z : values) out.push_back({z.real(), z.imag()});
  return out;
}

nlohmann::json named_json(const std::vector<analysis::Named>& names) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& n : names) out.push_back({{"name", n.name}, {"unit", n.unit}});
  return out;
}

}  // namespace

nlohmann::json linear_model_json(const analysis::LinearModel& m) {
  nlohmann::json j;
  j["time"] = m.time;
  j["jacobian"] = m.method;
  j["jacobian_reason"] = m.method_reason;
  j["loop_transfer"] = m.loop_transfer;
  j["constant_history_blocks"] = m.constant_history_blocks;
  j["states"] = named_json(m.states);
  j["inputs"] = named_json(m.inputs);
  j["outputs"] = named_json(m.outputs);
  j["A"] = matrix_json(m.A);
  j["B"] = matrix_json(m.B);
  j["C"] = matrix_json(m.C);
  j["D"] = matrix_json(m.D);
  j["poles"] = complex_json(analysis::poles(m));
  j["dc_gain"] = matrix_json(analysis::dc_gain(m));
  nlohmann::json zeros = nlohmann::json::object();
  for (size_t i = 0; i < m.outputs.size(); ++i)
    for (size_t k = 0; k < m.inputs.size(); ++k)
      zeros[m.outputs[i].name + "/" + m.inputs[k].name] = complex_json(analysis::zeros(m, int(i), int(k)));
  j["zeros"] = zeros;
  return j;
}

namespace {

// DIR/A.txt .. D.txt: whitespace-separated rows, full precision, no header, so that
// MATLAB's load('A.txt') and NumPy's loadtxt('A.txt', ndmin=2) read them; names.txt
// lists states, inputs and outputs in order.
void write_matrices(const std::string& dir, const analysis::LinearModel& m) {
  const std::pair<const char*, const Eigen::MatrixXd*> all[] = {{"A", &m.A}, {"B", &m.B}, {"C", &m.C}, {"D", &m.D}};
  for (const auto& [name, matrix] : all) {
    AtomicFile file((std::filesystem::path(dir) / (std::string(name) + ".txt")).string());
    file.stream() << std::setprecision(17);
    for (Eigen::Index i = 0; i < matrix->rows(); ++i) {
      for (Eigen::Index k = 0; k < matrix->cols(); ++k) file.stream() << (k ? " " : "") << (*matrix)(i, k);
      file.stream() << "\n";
    }
    file.commit();
  }
  AtomicFile names((std::filesystem::path(dir) / "names.txt").string());
  auto section = [&](const char* title, const std::vector<analysis::Named>& list) {
    names.stream() << "# " << title << "\n";
    for (const auto& n : list) names.stream() << n.name << (n.unit.empty() ? "" : " [" + n.unit + "]") << "\n";
  };
  section("states", m.states);
  section("inputs", m.inputs);
  section("outputs", m.outputs);
  names.commit();
}

int linearize(const LinearizeArgs& a) {
  const analysis::LinearModel m = linearize_from(a.analysis);
  if (!a.json.empty()) {
    AtomicFile file(a.json);
    nlohmann::json j = linear_model_json(m);
    j["diagram"] = a.analysis.diagram;
    file.stream() << j.dump(2) << "\n";
    file.commit();
  }
  if (!a.matrices.empty()) write_matrices(a.matrices, m);
  if (a.quiet) return 0;
  print_linear_summary(std::cout, m);
  std::cout << "states:";
  for (const auto& s : m.states) std::cout << " " << s.name << (s.unit.empty() ? "" : " [" + s.unit + "]");
  std::cout << "\ninputs:";
  for (const auto& s : m.inputs) std::cout << " " << s.name << (s.unit.empty() ? "" : " [" + s.unit + "]");
  std::cout << "\noutputs:";
  for (const auto& s : m.outputs) std::cout << " " << s.name << (s.unit.empty() ? "" : " [" + s.unit + "]");
  const Eigen::IOFormat format(6, 0, "  ", "\n", "    ", "");
  std::cout << "\nA =\n" << m.A.format(format) << "\nB =\n" << m.B.format(format) << "\nC =\n"
            << m.C.format(format) << "\nD =\n" << m.D.format(format) << "\n";
  return 0;
}

}  // namespace

Action add_linearize_command(CLI::App& app) {
  auto args = std::make_shared<LinearizeArgs>();
  CLI::App* sub = app.add_subcommand("linearize", "linearise a diagram at an operating point: A, B, C, D, poles, zeros");
  add_operating_point_options(*sub, args->analysis);
  add_analysis_point_options(*sub, args->analysis);
  sub->add_option("--json", args->json, "JSON file: names, units, matrices, poles, zeros, DC gain");
  sub->add_option("--matrices", args->matrices, "directory for A.txt, B.txt, C.txt, D.txt and names.txt (MATLAB load, NumPy loadtxt)");
  sub->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  return [args]() { return linearize(*args); };
}

}  // namespace blocksim::cli
