// A copy of the OcTree's leaf log-odds at map resolution, in blocks of 8^3 voxels hashed by
// block key. The OccupancyMap keeps it in lock-step with the tree (it computes each update here
// with the tree's float arithmetic, then applies the same update to the tree), and uses it where
// the tree would need a 16-level descent per voxel: skipping updates that cannot change a node,
// the old value of a changed voxel (entropy delta, class change), and neighbour queries
// (frontiers). Each block also carries the frontier flags of its voxels.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

namespace asu::occupancy {

enum class VoxelClass : unsigned char { kUnknown, kFree, kOccupied };

// OctoMap's rule (isNodeOccupied with the default threshold 0.5): log-odds >= 0 is occupied.
inline VoxelClass ClassOfLogOdds(float log_odds) {
  if (std::isnan(log_odds)) return VoxelClass::kUnknown;
  return log_odds >= 0.0f ? VoxelClass::kOccupied : VoxelClass::kFree;
}

class LogOddsMirror {
 public:
  static constexpr int kBlockBits = 3;
  static constexpr int kBlockSide = 1 << kBlockBits;
  static constexpr int kBlockVoxels = kBlockSide * kBlockSide * kBlockSide;
  static constexpr std::uint64_t kBlockKeyBits = 16 - kBlockBits;

  struct Block {
    Block() { log_odds.fill(std::nanf("")); }
    // Voxels at the lower clamp, where a miss changes nothing: most of a frame's free voxels,
    // answered from these 64 bytes without touching the values.
    std::array<std::uint64_t, kBlockVoxels / 64> at_min_bits{};
    std::array<std::uint64_t, kBlockVoxels / 64> frontier_bits{};
    int num_frontier = 0;
    std::array<float, kBlockVoxels> log_odds;  // NaN = unknown

    bool atMin(int i) const { return (at_min_bits[i >> 6] >> (i & 63)) & 1; }
    // Sets a value, keeping at_min_bits in step.
    void set(int i, float value, float clamp_min) {
      log_odds[i] = value;
      const std::uint64_t bit = 1ULL << (i & 63);
      at_min_bits[i >> 6] =
          value <= clamp_min ? (at_min_bits[i >> 6] | bit) : (at_min_bits[i >> 6] & ~bit);
    }
  };
  struct Entry {
    std::uint64_t key;
    std::unique_ptr<Block> block;
  };

  static std::uint64_t BlockKeyOf(const octomap::OcTreeKey& k) {
    return (static_cast<std::uint64_t>(k[0] >> kBlockBits)) |
           (static_cast<std::uint64_t>(k[1] >> kBlockBits) << kBlockKeyBits) |
           (static_cast<std::uint64_t>(k[2] >> kBlockBits) << (2 * kBlockKeyBits));
  }
  static int IndexInBlock(const octomap::OcTreeKey& k) {
    constexpr int m = kBlockSide - 1;
    return (k[0] & m) | ((k[1] & m) << kBlockBits) | ((k[2] & m) << (2 * kBlockBits));
  }
  // The key of voxel i of the block with the given block key.
  static octomap::OcTreeKey KeyOf(std::uint64_t block_key, int i);

  // nullptr when no voxel of the block is known. The last block found is cached (one thread).
  Block* find(const octomap::OcTreeKey& k) const;
  Block* findOrCreate(const octomap::OcTreeKey& k);

  float logOdds(const octomap::OcTreeKey& k) const {
    const Block* b = find(k);
    return b ? b->log_odds[IndexInBlock(k)] : std::nanf("");
  }
  VoxelClass classOf(const octomap::OcTreeKey& k) const { return ClassOfLogOdds(logOdds(k)); }

  // Every block, in creation order.
  const std::vector<Entry>& blocks() const { return entries_; }
  std::size_t numBlocks() const { return entries_.size(); }

 private:
  // Open addressing with linear probing over a power-of-two table at most half full: one cache
  // line per lookup, where a node-based hash map chases two or three pointers.
  struct Slot {
    std::uint64_t key;  // kEmpty when free
    Block* block;
  };
  static constexpr std::uint64_t kEmpty = ~0ULL;
  std::size_t slotOf(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void grow();

  std::vector<Entry> entries_;
  std::vector<Slot> slots_;
  int shift_ = 64;  // 64 - log2(slots_.size())
  mutable std::uint64_t cached_key_ = kEmpty;
  mutable Block* cached_block_ = nullptr;
};

}  // namespace asu::occupancy
