// A chain of K masses between two walls, coupled by unit springs, each with its own
// damper: x_k'' = x_(k-1) - 2 x_k + x_(k+1) - 0.3 x_k'. Built from scalar
// Integrators, Sums and Gains, so its Jacobian is known in closed form (tridiagonal
// in the positions) and the block-level sparsity pattern is the exact one. Blocks
// v<k>, x<k> (the states), acc<k>, two<k>, damp<k>; the walls are one Constant.
#pragma once

#include <functional>
#include <string>

#include "framework/model/diagram.h"

namespace blocksim::testing {

// x0(k): the initial position of mass k; every mass starts at rest.
inline Diagram mass_chain(int k_masses, const std::function<double(int)>& x0) {
  Diagram d("chain");
  d.add("Constant", "wall", {{"value", "0"}});
  for (int k = 0; k < k_masses; ++k) {
    std::string i = std::to_string(k);
    d.add("Integrator", "v" + i, {{"x0", "0"}});
    d.add("Integrator", "x" + i, {{"x0", std::to_string(x0(k))}});
    d.add("Sum", "acc" + i, {{"signs", "+-+-"}});
    d.add("Gain", "two" + i, {{"K", "2"}});
    d.add("Gain", "damp" + i, {{"K", "0.3"}});
    d.connect("acc" + i, "v" + i);
    d.connect("v" + i, "x" + i);
    d.connect("x" + i, "two" + i);
    d.connect("v" + i, "damp" + i);
  }
  for (int k = 0; k < k_masses; ++k) {
    std::string i = std::to_string(k);
    d.connect(k > 0 ? "x" + std::to_string(k - 1) : "wall", "acc" + i + ".in1");
    d.connect("two" + i, "acc" + i + ".in2");
    d.connect(k + 1 < k_masses ? "x" + std::to_string(k + 1) : "wall", "acc" + i + ".in3");
    d.connect("damp" + i, "acc" + i + ".in4");
  }
  return d;
}

}  // namespace blocksim::testing
