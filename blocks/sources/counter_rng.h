// A counter-based random number generator: the k-th number of a stream depends only
// on (seed, k), never on how many were drawn before or in which order, so a noise
// source gives the same sequence whatever the solver's step pattern, --jobs or the
// number of MPI ranks (DESIGN.md: results are deterministic).
// The mixing function is SplitMix64's finaliser (Steele, Lea & Flood, "Fast
// Splittable Pseudorandom Number Generators", OOPSLA 2014), applied to the key
// seed * phi64 + k twice over; normals by the Box-Muller transform (Box & Muller,
// Ann. Math. Statist. 29, 1958) from the uniforms of indices 2k and 2k+1.
#pragma once

#include <cstdint>

namespace blocksim::blocks {

std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t k);
// Uniform in (0, 1), never 0 or 1.
double counter_uniform(std::uint64_t seed, std::uint64_t k);
// Standard normal: mean 0, variance 1.
double counter_normal(std::uint64_t seed, std::uint64_t k);

}  // namespace blocksim::blocks
