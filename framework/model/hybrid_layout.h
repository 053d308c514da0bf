// The compiled layout of the hybrid part of a model: every block's modes,
// zero-crossing surfaces and discrete states in three flat buffers, the sample rates,
// and the per-block flags the evaluation loops read. Built by
// CompiledModel::link_hybrid (framework/model/compiled_model_hybrid.cpp) from the blocks'
// declarations and the resolved port widths; the views point into its own buffers,
// so it moves but never copies.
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
  HybridLayout() = default;
  HybridLayout(HybridLayout&&) = default;
  HybridLayout& operator=(HybridLayout&&) = default;
  HybridLayout(const HybridLayout&) = delete;
  HybridLayout& operator=(const HybridLayout&) = delete;

  std::vector<HybridView> views;           // per block
  std::vector<const HybridView*> view_of;  // per block; nullptr for a block without hybrid parts
  // Per declaration (blocks in diagram order): offset of its first element in the
  // buffer below, and its width.
  std::vector<int> mode_at, mode_width, zc_at, zc_width, xd_at, xd_width;
  std::vector<int> modes, mode_initial, mode_scratch;
  std::vector<double> zc;
  std::vector<signed char> crossed;
  std::vector<double> xd, xd_next, xd_initial;
  // Per surface element: owning block, "name" or "name[i]", declared direction (+1, -1, 0).
  std::vector<int> zc_block;
  std::vector<std::string> zc_name;
  std::vector<int> zc_direction;
  std::vector<int> mode_blocks, zc_blocks, discrete_blocks;  // diagram order
  std::vector<SampleRate> rates;
  std::vector<int> rate_index;        // per block: index into rates, -1 if not discrete
  std::vector<int> continuous_order;  // the outputs order without the discrete blocks
  // The part of continuous_order the surfaces need: the blocks with surfaces and,
  // backwards along the signals, every block whose outputs reach their inputs
  // through direct feedthrough. Most of a physical model (flows, chambers, friction)
  // lies downstream of a valve's voltage or a saturation's input, and CVODE
  // evaluates the surfaces after every step.
  std::vector<int> zc_order;
  std::vector<int> input_source;      // per global input: the global output feeding it
  std::vector<char> follow;           // per block: update its modes before every evaluation
  bool any_follow = false;            // some block's follow is set
  std::vector<char> skip;             // per block: a discrete block not at a hit now
  std::vector<char> suspended;        // per block: zero-crossing detection suspended
  bool detection = false;             // zero-crossing detection on (set by simulate)
};

}  // namespace blocksim
