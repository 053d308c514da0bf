// The compiled layout of the hybrid part of a model: where every block's modes,
// zero-crossing surfaces and discrete states sit in the workspace's three flat
// buffers (framework/model/workspace.h), the sample rates, and the block lists the
// evaluation loops run. Built by lay_out_hybrid (framework/model/hybrid_layout.cpp)
// from the blocks' declarations and the resolved port widths; immutable afterwards,
// so the runs of a sweep share it.
#pragma once

#include <string>
#include <vector>

#include "framework/block.h"

namespace blocksim {

// One discrete rate of the model: hits at offset + k*period.
struct SampleRate {
  double period = 0;
  double offset = 0;
  std::vector<int> blocks;  // discrete blocks at this rate, diagram order
};

struct HybridLayout {
  // Per declaration (blocks in diagram order): offset of its first element in the
  // workspace's buffer, and its width.
  std::vector<int> mode_at, mode_width, zc_at, zc_width, xd_at, xd_width;
  struct First {
    int mode = 0, zc = 0, xd = 0;
  };
  std::vector<First> first;  // per block: index of its first declaration above
  std::vector<char> hybrid;  // per block: it has modes, surfaces or discrete states
  int num_modes = 0, num_zc = 0, num_xd = 0;  // buffer sizes
  // Per surface element: owning block, "name" or "name[i]", declared direction (+1, -1, 0).
  std::vector<int> zc_block;
  std::vector<std::string> zc_name;
  std::vector<int> zc_direction;
  std::vector<int> mode_blocks, zc_blocks, discrete_blocks;  // diagram order
  std::vector<SampleRate> rates;
  std::vector<int> rate_index;        // per block: index into rates, -1 if not discrete
  std::vector<int> continuous_order;  // the outputs order without the discrete and constant blocks
  // Blocks of constant sample time without inputs or states (Constant): evaluated
  // once, when a workspace is created, and left out of every evaluation after.
  std::vector<int> constant_blocks;
  // The part of continuous_order the surfaces need: the blocks with surfaces and,
  // backwards along the signals, every block whose outputs reach their inputs
  // through direct feedthrough. Most of a physical model (flows, chambers, friction)
  // lies downstream of a valve's voltage or a saturation's input, and CVODE
  // evaluates the surfaces after every step.
  std::vector<int> zc_order;
  // The part of continuous_order a row needs: zc_order and, backwards from the
  // blocks of the logged signals, every block that reaches them through direct
  // feedthrough. A row computes only these (CompiledModel::compute_row_outputs).
  std::vector<int> row_order;
  std::vector<int> input_source;  // per global input: the global output feeding it
};

}  // namespace blocksim
