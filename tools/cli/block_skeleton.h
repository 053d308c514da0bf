// The files `blocksim new-block NAME` writes: a block (header and source), its
// GoogleTest test through the installed BlockHarness, and a CMakeLists.txt that
// builds them as a block library against the installed package. The block is a
// first-order lag, small but with everything a block declares (ports, a state, two
// checked parameters, analytic partials), so a newcomer edits something that works.
#pragma once

#include <string>
#include <vector>

namespace blocksim::cli {

struct SkeletonFile {
  std::string name;  // relative to the target directory
  std::string text;
};

// NAME must be a block type name in PascalCase ("FirstOrderLag"); InputError otherwise.
std::vector<SkeletonFile> block_skeleton(const std::string& name);

// "FirstOrderLag" -> "first_order_lag"
std::string snake_case(const std::string& pascal_case);

}  // namespace blocksim::cli
