// The diagram of bench_scaling: N copies of the cascade closed loop of
// diagrams/closed_loop_cascade.xml (a CascadeController around a PneumaticActuator
// from diagrams/lib, each with its own set point), as XML text for
// load_diagram_text. Header-only so the tests build the same diagram.
#pragma once

#include <string>

namespace blocksim::bench {

// `dir` is the diagram directory: the text includes lib/*.xml relative to it and is
// loaded as if it were the file DIR/actuator_array.xml. Logs the position of the
// first and of the last actuator as x_first and x_last.
inline std::string actuator_array_xml(int n, double t_end) {
  std::string s;
  s.reserve(static_cast<size_t>(n) * 700 + 1000);
  s += "<?xml version=\"1.0\"?>\n<diagram name=\"actuator_array\" version=\"1\">\n"
       "  <include file=\"lib/pneumatic_actuator.xml\"/>\n"
       "  <include file=\"lib/controllers.xml\"/>\n";
  for (int k = 0; k < n; ++k) {
    const std::string i = std::to_string(k);
    const std::string ref = "ref" + i, dref = "dref" + i, ctrl = "ctrl" + i, plant = "plant" + i;
    s += "  <block type=\"Constant\" name=\"" + ref + "\" value=\"0.35\"/>\n";
    s += "  <block type=\"Constant\" name=\"" + dref + "\" value=\"0\"/>\n";
    s += "  <subsystem type=\"CascadeController\" name=\"" + ctrl + "\"/>\n";
    s += "  <subsystem type=\"PneumaticActuator\" name=\"" + plant + "\"/>\n";
    s += "  <connect from=\"" + ref + "\" to=\"" + ctrl + ".ref\"/>\n";
    s += "  <connect from=\"" + dref + "\" to=\"" + ctrl + ".dref\"/>\n";
    s += "  <connect from=\"" + plant + ".x\" to=\"" + ctrl + ".x\"/>\n";
    s += "  <connect from=\"" + plant + ".v\" to=\"" + ctrl + ".v\"/>\n";
    s += "  <connect from=\"" + ctrl + ".u\" to=\"" + plant + ".u\"/>\n";
  }
  s += "  <log signal=\"plant0.x\" as=\"x_first\" unit=\"m\"/>\n";
  s += "  <log signal=\"plant" + std::to_string(n - 1) + ".x\" as=\"x_last\" unit=\"m\"/>\n";
  s += "  <simulation t_end=\"" + std::to_string(t_end) + "\" solver=\"cvode-bdf\" rtol=\"1e-6\" output_interval=\"1e-3\"/>\n";
  s += "</diagram>\n";
  return s;
}

}  // namespace blocksim::bench
