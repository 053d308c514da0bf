#include "framework/analysis/analysis_points.h"

#include <memory>

#include "framework/analysis/analysis_blocks.h"
#include "framework/error.h"
#include "framework/near_names.h"

namespace blocksim::analysis {

namespace {

constexpr const char* kPrefix = "__analysis/";

// Every name a signal may go by, for "did you mean".
std::vector<std::string> signal_names(const Diagram& diagram) {
  std::vector<std::string> names;
  for (const auto& log : diagram.logs()) names.push_back(log.column);
  for (int b = 0; b < static_cast<int>(diagram.blocks().size()); ++b)
    for (int p = 0; p < static_cast<int>(diagram.blocks()[b].block->outputs_decl().size()); ++p)
      names.push_back(diagram.output_name({b, p}));
  return names;
}

// A signal in one role, and the block that instruments it.
struct Point {
  PortRef signal;
  int block = -1;  // in the new diagram
};

void check_distinct(const Diagram& diagram, const std::vector<PortRef>& signals, const std::string& role) {
  for (size_t i = 0; i < signals.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (signals[i] == signals[j])
        throw InputError("signal '" + diagram.output_name(signals[i]) + "' is named twice as " + role);
}

}  // namespace

PortRef resolve_signal(const Diagram& diagram, const std::string& name) {
  for (const auto& log : diagram.logs())
    if (log.column == name) return log.signal;
  const auto dot = name.rfind('.');
  const int block = diagram.find_block(dot == std::string::npos ? name : name.substr(0, dot));
  if (block >= 0) return diagram.output(name);  // its messages name the block's ports
  throw InputError("no signal '" + name + "': name a logged column or an output port as BLOCK.PORT" +
                   [&] {
                     auto near = near_names(name, signal_names(diagram));
                     return near.empty() ? std::string() : " (did you mean " + quoted_list(near) + "?)";
                   }());
}

std::string signal_unit(const Diagram& diagram, PortRef signal) {
  for (const auto& log : diagram.logs())
    if (log.signal == signal && !log.unit.empty()) return log.unit;
  return diagram.blocks()[signal.block].block->outputs_decl()[signal.port].unit;
}

InstrumentedDiagram instrument(Diagram diagram, const AnalysisPoints& points) {
  auto resolve_all = [&](const std::vector<std::string>& names) {
    std::vector<PortRef> out;
    for (const auto& n : names) out.push_back(resolve_signal(diagram, n));
    return out;
  };
  const std::vector<PortRef> in_sig = resolve_all(points.inputs), out_sig = resolve_all(points.outputs),
                             open_sig = resolve_all(points.openings);
  std::vector<PortRef> injected = in_sig;
  injected.insert(injected.end(), open_sig.begin(), open_sig.end());
  check_distinct(diagram, injected, "an input or an opening");
  check_distinct(diagram, out_sig, "an output");

  InstrumentedDiagram result{Diagram(diagram.name()), {}, {}, false};
  Diagram& d = result.diagram;
  for (auto& b : diagram.blocks()) d.add_block(b.path, b.type, std::move(b.block), b.where);
  for (const auto& g : diagram.conditionals()) d.add_conditional(g);
  // The logs first: signal_unit reads them from the new diagram.
  for (const LogRequest& log : diagram.logs()) d.log(log.signal, log.column, log.where, log.unit);
  std::vector<Point> injections;
  auto add_injection = [&](PortRef signal, const std::string& name, bool opens, int k) {
    const std::string path = kPrefix + std::string(opens ? "open" : "in") + std::to_string(k);
    const int b = d.add_block(path, opens ? "AnalysisOpening" : "AnalysisInput",
                              std::make_unique<AnalysisInput>(opens, 0.0));
    injections.push_back({signal, b});
    d.connect(signal, PortRef{b, 0});
    result.inputs.push_back({name, path + ".d", signal_unit(d, signal), signal, opens});
  };
  for (size_t k = 0; k < in_sig.size(); ++k) add_injection(in_sig[k], points.inputs[k], false, int(k) + 1);
  for (size_t k = 0; k < open_sig.size(); ++k) add_injection(open_sig[k], points.openings[k], true, int(k) + 1);

  // The wires: a consumer of an injected signal reads its instrument instead.
  for (const Connection& c : diagram.connections()) {
    PortRef from = c.from;
    for (const Point& p : injections)
      if (p.signal == c.from) from = PortRef{p.block, 0};
    d.connect(from, c.to, c.where);
  }

  std::vector<PortRef> measured = out_sig;
  std::vector<std::string> measured_names = points.outputs;
  if (points.inputs.empty() && points.outputs.empty()) {
    measured = open_sig;  // the loop transfer at the openings
    measured_names = points.openings;
    result.loop_transfer = !open_sig.empty();
  }
  for (size_t k = 0; k < measured.size(); ++k) {
    const std::string path = kPrefix + std::string("out") + std::to_string(k + 1);
    const int b = d.add_block(path, "AnalysisOutput", std::make_unique<AnalysisOutput>());
    d.connect(measured[k], PortRef{b, 0});
    result.outputs.push_back({measured_names[k], path + ".w", signal_unit(d, measured[k]), measured[k], false});
  }
  return result;
}

}  // namespace blocksim::analysis
