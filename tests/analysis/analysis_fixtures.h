// Small diagrams with known linear behaviour, for the linear-analysis tests.
#pragma once

#include <string>

#include "framework/analysis/linearizer.h"
#include "framework/loader/xml_loader.h"

namespace blocksim::analysis::testing {

// m x'' = F - c x' - k x, F from a Constant named "force"; logs x and F.
inline std::string mass_spring_damper_xml(double m, double c, double k) {
  return R"(<diagram name="msd" version="1">
  <parameters>
    <param name="m" value=")" + std::to_string(m) + R"("/>
    <param name="c" value=")" + std::to_string(c) + R"("/>
    <param name="k" value=")" + std::to_string(k) + R"("/>
  </parameters>
  <block type="Constant" name="force" value="0"/>
  <block type="Sum" name="net" signs="+--"/>
  <block type="Gain" name="accel" K="1/m"/>
  <block type="Integrator" name="vel" x0="0"/>
  <block type="Integrator" name="pos" x0="0"/>
  <block type="Gain" name="damping" K="c"/>
  <block type="Gain" name="spring" K="k"/>
  <connect from="force" to="net.in1"/>
  <connect from="damping" to="net.in2"/>
  <connect from="spring" to="net.in3"/>
  <connect from="net" to="accel"/>
  <connect from="accel" to="vel"/>
  <connect from="vel" to="pos"/>
  <connect from="vel" to="damping"/>
  <connect from="pos" to="spring"/>
  <log signal="pos" as="x" unit="m"/>
  <log signal="force" as="F" unit="N"/>
  <simulation t_end="1"/>
</diagram>)";
}

// PI (the PID block, Kd = 0) around K/(tau s + 1), K = tau = 1 (loop_margins_test.cpp
// works out its margins); logs the plant output y and the controller output u.
inline std::string pi_loop_xml() {
  return R"(<diagram name="pi_lag" version="1">
  <block type="Constant" name="ref" value="1"/>
  <block type="Sum" name="error" signs="+-"/>
  <block type="PID" name="pid" Kp="1" Ki="0.5" Kd="0"/>
  <block type="TransferFunction" name="plant" num="1" den="1, 1"/>
  <connect from="ref" to="error.in1"/>
  <connect from="plant" to="error.in2"/>
  <connect from="error" to="pid.e"/>
  <connect from="pid.u" to="plant"/>
  <log signal="plant" as="y"/>
  <log signal="pid.u" as="u"/>
  <simulation t_end="1"/>
</diagram>)";
}

inline Diagram load_text(const std::string& xml) { return std::move(load_diagram_text(xml, "test.xml").diagram); }

inline LinearModel linearize_text(const std::string& xml, AnalysisPoints points, const std::string& jacobian = "auto",
                                  OperatingPoint op = {}) {
  return linearize(load_text(xml), op, {std::move(points), jacobian});
}

}  // namespace blocksim::analysis::testing
