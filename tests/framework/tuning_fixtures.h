// Diagrams with known answers for the tuner, objective, template and sweep tests,
// written to a temporary directory.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/scratch_dir.h"

namespace blocksim::testing {

// A scratch directory per test process, removed when the process ends (a folder
// named after the pid was left behind by every test process: hundreds per suite).
inline std::filesystem::path scratch_dir() {
  static const ScratchDir dir("blocksim_tuning");
  return dir.path();
}

inline std::string write_file(const std::string& name, const std::string& text) {
  auto path = scratch_dir() / name;
  std::ofstream(path) << text;
  return path.string();
}

// The whole file ("" when it does not exist).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// x' = u, u = K (0 - x), x(0) = 1: x = exp(-K t). The logged "e" is the error weighted
// by sqrt(1 + K^2), so its ISE is the LQR cost integral of x^2 + u^2 dt
// = (1 + K^2) / (2 K) (1 - exp(-2 K t_end)): minimal at K = 1, where it is 1.
// Its XML, named `name`, simulated to `t_end` on an output grid of `dt` (as texts).
inline std::string first_order_loop_xml(const std::string& name, const std::string& t_end, const std::string& dt) {
  return R"xml(<?xml version="1.0"?>
<diagram name=")xml" + name + R"xml(" version="1">
  <parameters>
    <param name="K" value="3" unit="1/s"/>
    <param name="x0" value="1"/>
  </parameters>
  <block type="Constant" name="ref" value="0"/>
  <block type="Sum" name="err" signs="+-"/>
  <block type="Gain" name="ctrl" K="K"/>
  <block type="Integrator" name="plant" x0="x0"/>
  <block type="Gain" name="weighted" K="sqrt(1 + K^2)"/>
  <connect from="ref" to="err.in1"/>
  <connect from="plant" to="err.in2"/>
  <connect from="err" to="ctrl"/>
  <connect from="ctrl" to="plant"/>
  <connect from="err" to="weighted"/>
  <log signal="plant" as="x"/>
  <log signal="ref" as="x_ref"/>
  <log signal="weighted" as="e"/>
  <simulation t_end=")xml" + t_end + R"xml(" rtol="1e-9" output_interval=")xml" + dt + R"xml("/>
</diagram>
)xml";
}

inline std::string first_order_loop() {
  return write_file("first_order_loop.xml", first_order_loop_xml("first_order_loop", "20", "1e-3"));
}

// y = 1/sqrt(1 - a) * exp(-t): not finite for a >= 1, so the solver fails there.
inline std::string fails_above_one() {
  return write_file("fails_above_one.xml", R"xml(<?xml version="1.0"?>
<diagram name="fails_above_one" version="1">
  <parameters>
    <param name="a" value="0"/>
  </parameters>
  <block type="Constant" name="c" value="a"/>
  <block type="Fcn" name="f" expr="(u - 0.5)*(u - 0.5) + 1/sqrt(1 - u)"/>
  <block type="Integrator" name="i"/>
  <connect from="c" to="f"/>
  <connect from="f" to="i"/>
  <log signal="f" as="e"/>
  <simulation t_end="1" output_interval="0.01"/>
</diagram>
)xml");
}

}  // namespace blocksim::testing
