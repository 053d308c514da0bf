#include "blocks/sources/counter_rng.h"

#include <cmath>
#include <numbers>

namespace blocksim::blocks {
namespace {

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t k) {
  return mix(mix(seed * 0x9e3779b97f4a7c15ULL + k) + 0x9e3779b97f4a7c15ULL);
}

double counter_uniform(std::uint64_t seed, std::uint64_t k) {
  // The top 53 bits, centred in their interval: (n + 1/2) / 2^53.
  return (static_cast<double>(counter_hash(seed, k) >> 11) + 0.5) * 0x1.0p-53;
}

double counter_normal(std::uint64_t seed, std::uint64_t k) {
  const double u1 = counter_uniform(seed, 2 * k), u2 = counter_uniform(seed, 2 * k + 1);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

}  // namespace blocksim::blocks
