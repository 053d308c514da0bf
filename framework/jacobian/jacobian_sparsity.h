// The structural sparsity of the ODE Jacobian d(dx/dt)/dx of a compiled model (its
// colouring and the coloured difference quotients are framework/solvers/sparsity_pattern.h).
//
// Where the pattern comes from: state j (of block B) can influence derivative i (of
// block A) only if A's derivatives read an input whose signal is an output of B, or
// an output reachable from one of B's outputs through direct-feedthrough edges
// (the same graph the compiler sorts), or if A == B. It is conservative at block
// granularity, since a block declares which inputs each output reads but not which
// states: every output of a block with states may depend on all its states, and its
// derivatives on all its states and all its inputs. So the pattern is a superset of
// the true nonzeros exactly where a block's hook does not use something it could
// (a Chamber's volume output ignores its pressure state), never a subset.
#pragma once

#include "framework/solvers/sparsity_pattern.h"

namespace blocksim {

class CompiledModel;

// The pattern of a compiled model's Jacobian (see the file comment). Linear in the
// size of the feedthrough graph times the typical fan-out of a state's influence.
SparsityPattern jacobian_sparsity(const CompiledModel& model);

}  // namespace blocksim
