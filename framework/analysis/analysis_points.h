// Analysis points: where a linearisation injects its inputs, measures its outputs and
// opens loops, as Simulink Control Design's linear analysis points.
//
// A signal is named by a logged column ("x", "u") or by its output port in the flat
// diagram ("plant/piston.x", "ctrl/limit.y"). Every point is added by editing the
// flat Diagram before it is compiled (analysis_blocks.h), so the engine needs no
// hook of its own:
//   input  at S: the consumers of S read S + d (an AnalysisInput, d = 0 at the
//                operating point); u = d.
//   output at S: an AnalysisOutput reads S; y = S.
//   open   at S: the consumers of S read a free value d instead (an AnalysisInput in
//                its loop-break form, d starting at S's value at the operating point),
//                so the loop through S is open there. With no input or output given,
//                the opening itself is the analysis point of the loop transfer:
//                u = d, y = S, L(s) = -y/u (negative feedback, as Simulink's loop
//                transfer), so that the margins of L are the loop's.
#pragma once

#include <string>
#include <vector>

#include "framework/model/diagram.h"

namespace blocksim::analysis {

struct AnalysisPoints {
  std::vector<std::string> inputs, outputs, openings;  // signal names
};

// One instrumented point: what it is called and the state that carries it.
struct PointState {
  std::string name;         // the signal as the user named it
  std::string state;        // "__analysis/in1.d"
  std::string unit;         // the signal's unit, "" when undeclared
  PortRef signal;           // in the instrumented diagram
  bool opens = false;       // a loop break: d must start at the signal's value
};

struct InstrumentedDiagram {
  Diagram diagram;
  std::vector<PointState> inputs, outputs;
  // True when the outputs are the openings' own signals measured against their free
  // inputs (the loop transfer): then the output sign is flipped, L = -y/u.
  bool loop_transfer = false;
};

// The output port a signal name denotes: a logged column first, else "block.port".
// InputError naming the signal and the nearest names when neither exists. (A signal
// must be scalar: compiling the instrumented diagram says so for a wider one.)
PortRef resolve_signal(const Diagram& diagram, const std::string& name);

// The diagram with the points added (the blocks are moved out of `diagram`).
// InputError for an unknown signal or a signal named twice in one role.
InstrumentedDiagram instrument(Diagram diagram, const AnalysisPoints& points);

// The unit a signal is logged with or its port declares ("" when neither).
std::string signal_unit(const Diagram& diagram, PortRef signal);

}  // namespace blocksim::analysis
