// Block indices packed into 64-bit keys, and a flat open-addressing set of such keys. The
// integrator inserts one key per pixel run, so the set must be much cheaper than a node-based
// std::unordered_set; clearing costs the number of keys inserted, not the capacity.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "asu_core/voxel_grid.h"

namespace asu::fusion {

// 21 bits per axis: block coordinates in [-2^20, 2^20). The top bit stays 0.
constexpr int kBlockKeyBitsPerAxis = 21;
constexpr int kMaxBlockCoordinate = (1 << (kBlockKeyBitsPerAxis - 1)) - 1;

inline bool BlockIndexPackable(const BlockIndex& index) {
  const int lo = -kMaxBlockCoordinate - 1;
  return index.x() >= lo && index.x() <= kMaxBlockCoordinate && index.y() >= lo &&
         index.y() <= kMaxBlockCoordinate && index.z() >= lo && index.z() <= kMaxBlockCoordinate;
}

inline std::uint64_t PackBlockIndex(int x, int y, int z) {
  constexpr std::uint64_t kMask = (1ull << kBlockKeyBitsPerAxis) - 1;
  constexpr std::int64_t kOffset = 1ll << (kBlockKeyBitsPerAxis - 1);
  return ((static_cast<std::uint64_t>(x + kOffset) & kMask) << (2 * kBlockKeyBitsPerAxis)) |
         ((static_cast<std::uint64_t>(y + kOffset) & kMask) << kBlockKeyBitsPerAxis) |
         (static_cast<std::uint64_t>(z + kOffset) & kMask);
}
inline std::uint64_t PackBlockIndex(const BlockIndex& i) {
  return PackBlockIndex(i.x(), i.y(), i.z());
}

inline BlockIndex UnpackBlockIndex(std::uint64_t key) {
  constexpr std::uint64_t kMask = (1ull << kBlockKeyBitsPerAxis) - 1;
  constexpr int kOffset = 1 << (kBlockKeyBitsPerAxis - 1);
  return BlockIndex(static_cast<int>((key >> (2 * kBlockKeyBitsPerAxis)) & kMask) - kOffset,
                    static_cast<int>((key >> kBlockKeyBitsPerAxis) & kMask) - kOffset,
                    static_cast<int>(key & kMask) - kOffset);
}

class BlockKeySet {
 public:
  BlockKeySet();
  // Returns true when the key was not in the set yet. Inline: the integrator calls it for every
  // band whose blocks change, mostly for keys already present.
  bool insert(std::uint64_t key) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = slotOf(key);; i = (i + 1) & mask) {
      if (slots_[i] == key) return false;
      if (slots_[i] == kEmpty) {
        slots_[i] = key;
        keys_.push_back(key);
        // Keep the load at or below one half so that probe runs stay short.
        if (2 * keys_.size() > slots_.size()) grow();
        return true;
      }
    }
  }
  bool contains(std::uint64_t key) const;
  void clear();
  std::size_t size() const { return keys_.size(); }
  // The keys in insertion order (deterministic for a deterministic sequence of inserts).
  const std::vector<std::uint64_t>& keys() const { return keys_; }

 private:
  static constexpr std::uint64_t kEmpty = ~0ull;  // never a packed key (top bit set)
  std::size_t slotOf(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void grow();

  std::vector<std::uint64_t> slots_;
  std::vector<std::uint64_t> keys_;
  int shift_;
};

}  // namespace asu::fusion
