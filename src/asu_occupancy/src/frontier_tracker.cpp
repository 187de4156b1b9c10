#include "asu_occupancy/frontier_tracker.h"

#include <algorithm>
#include <cmath>

#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

// Smallest / largest key whose voxel centre (k - offset + 0.5) * s lies in [lo, hi].
int MinKeyWithCentreAbove(double lo_m, double s) {
  return static_cast<int>(std::ceil(lo_m / s - 0.5)) + kKeyOffset;
}
int MaxKeyWithCentreBelow(double hi_m, double s) {
  return static_cast<int>(std::floor(hi_m / s - 0.5)) + kKeyOffset;
}

}  // namespace

FrontierTracker::FrontierTracker(const OccupancyConfig& config)
    : min_key_z_(MinKeyWithCentreAbove(config.frontier_min_z_m, config.voxel_size_m)),
      max_key_z_(MaxKeyWithCentreBelow(config.frontier_max_z_m, config.voxel_size_m)) {}

bool FrontierTracker::qualifies(const octomap::OcTreeKey& k, const LogOddsMirror& mirror) const {
  if (k[2] < min_key_z_ || k[2] > max_key_z_) return false;
  const LogOddsMirror::Block* block = mirror.find(k);
  if (!block ||
      ClassOfLogOdds(block->log_odds[LogOddsMirror::IndexInBlock(k)]) != VoxelClass::kFree) {
    return false;
  }
  constexpr int kLocalMask = LogOddsMirror::kBlockSide - 1;
  for (int axis = 0; axis < 3; ++axis) {
    for (int dir = -1; dir <= 1; dir += 2) {
      const int n = static_cast<int>(k[axis]) + dir;
      if (n < 0 || n > 65535) return true;  // beyond the tree: unknown
      octomap::OcTreeKey nk = k;
      nk[axis] = static_cast<octomap::key_type>(n);
      // Neighbours inside the same block are read directly (no hash lookup).
      const bool same_block = ((k[axis] & kLocalMask) + dir) >= 0 &&
                              ((k[axis] & kLocalMask) + dir) < LogOddsMirror::kBlockSide;
      const float l =
          same_block ? block->log_odds[LogOddsMirror::IndexInBlock(nk)] : mirror.logOdds(nk);
      if (std::isnan(l)) return true;
    }
  }
  return false;
}

bool FrontierTracker::isFrontier(const octomap::OcTreeKey& k, const LogOddsMirror& mirror) const {
  const LogOddsMirror::Block* block = mirror.find(k);
  if (!block) return false;
  const int i = LogOddsMirror::IndexInBlock(k);
  return (block->frontier_bits[i >> 6] >> (i & 63)) & 1;
}

void FrontierTracker::recheck(const octomap::OcTreeKey& k, LogOddsMirror* mirror) {
  const bool now = qualifies(k, *mirror);
  LogOddsMirror::Block* block = mirror->find(k);
  if (!block) return;  // unknown voxels are never frontiers and carry no flag
  const int i = LogOddsMirror::IndexInBlock(k);
  std::uint64_t& word = block->frontier_bits[i >> 6];
  const std::uint64_t bit = 1ULL << (i & 63);
  const bool before = word & bit;
  if (now == before) return;
  if (now) {
    word |= bit;
    ++block->num_frontier;
    ++count_;
  } else {
    word &= ~bit;
    --block->num_frontier;
    --count_;
  }
}

void FrontierTracker::onClassChange(const octomap::OcTreeKey& k, VoxelClass before,
                                    LogOddsMirror* mirror) {
  recheck(k, mirror);
  if (before != VoxelClass::kUnknown) return;
  for (int axis = 0; axis < 3; ++axis) {
    for (int dir = -1; dir <= 1; dir += 2) {
      const int n = static_cast<int>(k[axis]) + dir;
      if (n < 0 || n > 65535) continue;
      octomap::OcTreeKey nk = k;
      nk[axis] = static_cast<octomap::key_type>(n);
      recheck(nk, mirror);
    }
  }
}

std::vector<octomap::OcTreeKey> FrontierTracker::keys(const LogOddsMirror& mirror) const {
  std::vector<std::uint64_t> codes;
  codes.reserve(count_);
  for (const auto& [block_key, block] : mirror.blocks()) {
    if (block->num_frontier == 0) continue;
    for (int w = 0; w < static_cast<int>(block->frontier_bits.size()); ++w) {
      for (std::uint64_t bits = block->frontier_bits[w]; bits; bits &= bits - 1) {
        const int i = w * 64 + __builtin_ctzll(bits);
        codes.push_back(MortonOfKey(LogOddsMirror::KeyOf(block_key, i)));
      }
    }
  }
  std::sort(codes.begin(), codes.end());
  std::vector<octomap::OcTreeKey> out;
  out.reserve(codes.size());
  for (std::uint64_t c : codes) out.push_back(KeyOfMorton(c));
  return out;
}

}  // namespace asu::occupancy
