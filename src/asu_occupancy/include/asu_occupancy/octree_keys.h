// OctoMap keys and the shared voxel grid. At resolution s, OctoMap's key k names the cell with
// centre ((k - 32768) + 0.5) * s, which is asu_core's VoxelCenter(i = k - 32768): the same cells.
// (Points exactly on a cell border may fall on either side: OctoMap floors p * (1/s), asu_core
// floors p / s, and the two roundings differ for some borders such as 0.15 m.)
// Morton codes interleave a key's bits so that sorting them groups keys by octree child at
// every depth, which lets one pass update all touched paths of the tree.
#pragma once

#include <cstdint>

#include <octomap/OcTree.h>

#include "asu_core/voxel_grid.h"

namespace asu::occupancy {

constexpr int kTreeDepth = 16;
constexpr int kKeyOffset = 32768;  // OctoMap's tree_max_val at depth 16

inline VoxelIndex VoxelIndexOfKey(const octomap::OcTreeKey& key) {
  return VoxelIndex(static_cast<int>(key[0]) - kKeyOffset, static_cast<int>(key[1]) - kKeyOffset,
                    static_cast<int>(key[2]) - kKeyOffset);
}

// The key of a voxel index; false when the index lies outside the tree (|i| > 32768).
inline bool KeyOfVoxelIndex(const VoxelIndex& v, octomap::OcTreeKey* key) {
  for (int i = 0; i < 3; ++i) {
    const int k = v[i] + kKeyOffset;
    if (k < 0 || k > 65535) return false;
    (*key)[i] = static_cast<octomap::key_type>(k);
  }
  return true;
}

namespace detail {
// Spreads the 16 bits of v so that bit b lands on bit 3b.
inline std::uint64_t SpreadBits3(std::uint64_t v) {
  v &= 0xffffULL;
  v = (v | (v << 16)) & 0x0000ff0000ffULL;
  v = (v | (v << 8)) & 0x00f00f00f00fULL;
  v = (v | (v << 4)) & 0x0c30c30c30c3ULL;
  v = (v | (v << 2)) & 0x249249249249ULL;
  return v;
}
inline std::uint64_t CompactBits3(std::uint64_t v) {
  v &= 0x249249249249ULL;
  v = (v | (v >> 2)) & 0x0c30c30c30c3ULL;
  v = (v | (v >> 4)) & 0x00f00f00f00fULL;
  v = (v | (v >> 8)) & 0x0000ff0000ffULL;
  v = (v | (v >> 16)) & 0xffffULL;
  return v;
}
}  // namespace detail

// 48-bit Morton code; bits 3b..3b+2 are OctoMap's child index at bit b (x + 2y + 4z).
inline std::uint64_t MortonOfKey(const octomap::OcTreeKey& key) {
  return detail::SpreadBits3(key[0]) | (detail::SpreadBits3(key[1]) << 1) |
         (detail::SpreadBits3(key[2]) << 2);
}

inline octomap::OcTreeKey KeyOfMorton(std::uint64_t code) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(detail::CompactBits3(code)),
                            static_cast<octomap::key_type>(detail::CompactBits3(code >> 1)),
                            static_cast<octomap::key_type>(detail::CompactBits3(code >> 2)));
}

constexpr std::uint64_t kMortonMask = (1ULL << 48) - 1;

}  // namespace asu::occupancy
