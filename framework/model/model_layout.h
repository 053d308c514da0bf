// The compiled layout of a diagram: everything compile() derives from its structure
// (ports, widths, wiring, declarations, sample times) and nothing that a run
// changes. Execution order, where every signal, state, mode, surface and discrete
// state sits in a workspace's buffers, the algebraic loops and their unknowns, the
// logged columns. Immutable once built, so one layout serves every run of a sweep
// from any number of threads; each run brings its own blocks (their parameter
// values) and its own workspace (framework/model/workspace.h).
#pragma once

#include <string>
#include <vector>

#include "framework/model/conditional_layout.h"
#include "framework/model/diagram.h"
#include "framework/model/hybrid_layout.h"

namespace blocksim {

// One strong component of the direct-feedthrough graph.
struct AlgebraicLoop {
  std::vector<std::string> ports;    // "block.port" of every output in the loop
  std::vector<std::string> tearing;  // the torn outputs (framework/model/tearing.h)
  int unknowns = 0;                  // their total width: IDA's algebraic unknowns
  SourceLocation where;              // a block of the loop, for messages
  // "algebraic loop through s.y, g1.y, g2.y (tearing s.y)"
  std::string describe() const;
};

// The torn loops: the consumers of a torn signal read a guess slot, one unknown z per
// element, placed after the outputs in the signal buffer.
struct LoopLayout {
  std::vector<AlgebraicLoop> loops;
  std::vector<int> computed;  // per unknown: offset of the torn signal element in the signals
  std::vector<int> guess;     // per unknown: offset of its guess slot in the signals
  std::vector<std::string> names;
  std::vector<int> loop_of;
};

struct ModelLayout {
  // Per block, diagram order: its first global input and output, its first state.
  struct Slot {
    int in_first = 0;
    int out_first = 0;
    int x_offset = 0;
  };
  std::vector<Slot> slots;
  std::vector<int> output_order;  // block evaluations for outputs, may repeat a block
  std::vector<int> state_blocks;  // blocks with states
  int num_signals = 0;            // outputs, then the loops' guess slots
  int num_states = 0;
  std::vector<int> in_width, out_width;  // per global input / output
  std::vector<int> in_offset;            // per global input: the signal it reads (an output or a guess slot)
  std::vector<int> out_offset;           // per global output: offset in the signals
  std::vector<int> out_global_first;     // per block: index of its first global output
  std::vector<std::string> signal_names; // per signal element, for messages
  std::vector<std::string> state_names;
  std::vector<std::string> order_names;
  std::vector<std::string> log_columns;
  std::vector<std::string> log_units;
  std::vector<int> log_offsets;  // per log column: offset in the signals
  LoopLayout loops;
  HybridLayout hybrid;
  ConditionalLayout conditional;  // the conditional subsystems

  int diagram_block_of_output(int global_output) const;
  PortRef output_port_of(int global_output) const;
};

// Lays out the hybrid part of L (after its slots, widths and outputs order): modes,
// surfaces, discrete states, rates, the continuous and surface orders; checks the
// rate transitions. InputError naming the block otherwise.
// (framework/model/hybrid_layout.cpp)
void lay_out_hybrid(ModelLayout& L, const Diagram& d, std::vector<int> input_source);

}  // namespace blocksim
