// splitmix64 (Steele, Lea & Flood 2014), shared by the seeded sensor models of this module: one
// add and two multiply-xorshift rounds per 64 bits, passes BigCrush, and any seed (even 0) gives
// a good stream. Internal header.
#pragma once

#include <cstdint>

namespace asu::sim {

inline std::uint64_t SplitMix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The stream state for a seed: one mixing round, so that neighbouring seeds start far apart.
inline std::uint64_t SplitMixStateForSeed(std::uint64_t seed) { return SplitMix64(&seed); }

}  // namespace asu::sim
