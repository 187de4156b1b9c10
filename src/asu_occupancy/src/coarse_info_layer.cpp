#include "asu_occupancy/coarse_info_layer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#include <octomap/octomap_utils.h>

#include "asu_occupancy/occupancy_entropy.h"
#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

// A cell index packed into 63 bits, x in the high bits: sorting codes sorts cells by (x, y, z).
// Cell indices lie within +-2^15 (those of the voxels, cells at least one voxel wide).
constexpr int kCodeBits = 21;
constexpr std::int64_t kCodeOffset = 1 << 20;
constexpr std::uint64_t kCodeMask = (1ULL << kCodeBits) - 1;

std::uint64_t CodeOf(const Eigen::Vector3i& c) {
  return (static_cast<std::uint64_t>(c.x() + kCodeOffset) << (2 * kCodeBits)) |
         (static_cast<std::uint64_t>(c.y() + kCodeOffset) << kCodeBits) |
         static_cast<std::uint64_t>(c.z() + kCodeOffset);
}

Eigen::Vector3i CellOfCode(std::uint64_t code) {
  const auto axis = [&](int shift) {
    return static_cast<int>(static_cast<std::int64_t>((code >> shift) & kCodeMask) - kCodeOffset);
  };
  return Eigen::Vector3i(axis(2 * kCodeBits), axis(kCodeBits), axis(0));
}

void SortUnique(std::vector<std::uint64_t>* codes) {
  std::sort(codes->begin(), codes->end());
  codes->erase(std::unique(codes->begin(), codes->end()), codes->end());
}

}  // namespace

CoarseInfoLayer::CoarseInfoLayer(const OccupancyConfig& config)
    : cell_voxels_(config.info_cell_voxels),
      cell_shift_((cell_voxels_ & (cell_voxels_ - 1)) == 0 ? __builtin_ctz(cell_voxels_) : -1),
      hit_log_odds_(octomap::logodds(config.prob_hit)),
      miss_log_odds_(octomap::logodds(config.prob_miss)),
      clamp_min_(octomap::logodds(config.clamping_min_prob)),
      clamp_max_(octomap::logodds(config.clamping_max_prob)),
      mark_filter_(std::size_t(1) << kMarkFilterBits, kNoCode),
      gain_cache_(std::size_t(1) << kGainCacheBits) {
  assert(config.validate().ok());
}

Eigen::Vector3i CoarseInfoLayer::cellOfKey(const octomap::OcTreeKey& key) const {
  // A frame marks some 10^5 voxels: shift where n is a power of two (arithmetic shift, floor
  // for negative indices as FloorDiv), divide otherwise.
  if (cell_shift_ >= 0) {
    return Eigen::Vector3i((static_cast<int>(key[0]) - kKeyOffset) >> cell_shift_,
                           (static_cast<int>(key[1]) - kKeyOffset) >> cell_shift_,
                           (static_cast<int>(key[2]) - kKeyOffset) >> cell_shift_);
  }
  return Eigen::Vector3i(FloorDiv(static_cast<int>(key[0]) - kKeyOffset, cell_voxels_),
                         FloorDiv(static_cast<int>(key[1]) - kKeyOffset, cell_voxels_),
                         FloorDiv(static_cast<int>(key[2]) - kKeyOffset, cell_voxels_));
}

void CoarseInfoLayer::markVoxel(const octomap::OcTreeKey& key) { markCell(CodeOf(cellOfKey(key))); }

void CoarseInfoLayer::markCell(std::uint64_t code) {
  // A frame marks each dirty cell many times (once per changed voxel and per neighbour); the
  // filter drops most repeats for a few ns, refresh() the rest.
  std::uint64_t& seen = mark_filter_[(code * 0x9E3779B97F4A7C15ULL) >> (64 - kMarkFilterBits)];
  if (seen == code) return;
  seen = code;
  dirty_codes_.push_back(code);
}

void CoarseInfoLayer::markVoxelAndNeighbours(const octomap::OcTreeKey& key) {
  const Eigen::Vector3i cell = cellOfKey(key);
  markCell(CodeOf(cell));
  for (int axis = 0; axis < 3; ++axis) {
    const int k = key[axis];
    const int local = k - kKeyOffset - cell[axis] * cell_voxels_;  // in [0, n)
    // Neighbours inside the voxel's own cell are covered by its mark; those beyond the tree
    // are unknown and carry no flag.
    if (local == 0 && k > 0) {
      Eigen::Vector3i other = cell;
      --other[axis];
      markCell(CodeOf(other));
    }
    if (local == cell_voxels_ - 1 && k < 65535) {
      Eigen::Vector3i other = cell;
      ++other[axis];
      markCell(CodeOf(other));
    }
  }
}

std::int64_t CoarseInfoLayer::quantizedGain(float log_odds) const {
  std::uint32_t bits;
  std::memcpy(&bits, &log_odds, sizeof(bits));
  GainSlot& slot = gain_cache_[(bits * 0x9E3779B1u) >> (32 - kGainCacheBits)];
  if (slot.bits != bits) {
    slot.bits = bits;
    slot.quanta = std::llround(
        ExpectedGainNats(log_odds, hit_log_odds_, miss_log_odds_, clamp_min_, clamp_max_) /
        kEntropyQuantumNats);
  }
  return slot.quanta;
}

CoarseInfoLayer::Cell CoarseInfoLayer::computeCell(const Eigen::Vector3i& cell,
                                                   const LogOddsMirror& mirror) const {
  // The cell's key range per axis, cut to the tree's keys.
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, cell[a] * cell_voxels_ + kKeyOffset);
    hi[a] = std::min(65535, cell[a] * cell_voxels_ + cell_voxels_ - 1 + kKeyOffset);
    if (lo[a] > hi[a]) return Cell();
  }
  constexpr int kBits = LogOddsMirror::kBlockBits;
  constexpr int kMask = LogOddsMirror::kBlockSide - 1;
  int known = 0, occupied = 0, frontier = 0;
  std::int64_t quanta = 0;
  // Block by block (one block when n divides 8), then the cell's voxels inside the block.
  for (int bz = lo[2] >> kBits; bz <= hi[2] >> kBits; ++bz) {
    for (int by = lo[1] >> kBits; by <= hi[1] >> kBits; ++by) {
      for (int bx = lo[0] >> kBits; bx <= hi[0] >> kBits; ++bx) {
        const int b[3] = {bx, by, bz};
        const octomap::OcTreeKey corner(static_cast<octomap::key_type>(bx << kBits),
                                        static_cast<octomap::key_type>(by << kBits),
                                        static_cast<octomap::key_type>(bz << kBits));
        const LogOddsMirror::Block* block = mirror.find(corner);
        if (!block) continue;
        int l0[3], l1[3];
        for (int a = 0; a < 3; ++a) {
          l0[a] = std::max(lo[a], b[a] << kBits) & kMask;
          l1[a] = std::min(hi[a], (b[a] << kBits) | kMask) & kMask;
        }
        for (int z = l0[2]; z <= l1[2]; ++z) {
          for (int y = l0[1]; y <= l1[1]; ++y) {
            for (int x = l0[0]; x <= l1[0]; ++x) {
              const int i = x | (y << kBits) | (z << (2 * kBits));
              const float l = block->log_odds[i];
              if (std::isnan(l)) continue;
              ++known;
              occupied += l >= 0.0f;
              frontier += (block->frontier_bits[i >> 6] >> (i & 63)) & 1;
              quanta += quantizedGain(l);
            }
          }
        }
      }
    }
  }
  Cell out;
  out.known = static_cast<std::uint16_t>(known);
  out.occupied = static_cast<std::uint16_t>(occupied);
  out.frontier = static_cast<std::uint16_t>(frontier);
  out.geometry_info_nats = static_cast<float>(static_cast<double>(quanta) * kEntropyQuantumNats);
  return out;
}

void CoarseInfoLayer::refresh(const LogOddsMirror& mirror) {
  SortUnique(&dirty_codes_);
  for (std::uint64_t code : dirty_codes_) {
    const Eigen::Vector3i index = CellOfCode(code);
    const Cell now = computeCell(index, mirror);
    const auto it = cells_.find(index);
    if (now.known == 0) {
      if (it == cells_.end()) continue;
      cells_.erase(it);
    } else if (it == cells_.end()) {
      cells_.emplace(index, now);
    } else if (it->second != now) {
      it->second = now;
    } else {
      continue;
    }
    changed_codes_.push_back(code);
  }
  dirty_codes_.clear();
  std::fill(mark_filter_.begin(), mark_filter_.end(), kNoCode);
}

const CoarseInfoLayer::Cell* CoarseInfoLayer::find(const Eigen::Vector3i& cell) const {
  const auto it = cells_.find(cell);
  return it == cells_.end() ? nullptr : &it->second;
}

std::vector<Eigen::Vector3i> CoarseInfoLayer::takeChanged() {
  SortUnique(&changed_codes_);
  std::vector<Eigen::Vector3i> out;
  out.reserve(changed_codes_.size());
  for (std::uint64_t code : changed_codes_) out.push_back(CellOfCode(code));
  changed_codes_.clear();
  return out;
}

std::vector<std::pair<Eigen::Vector3i, CoarseInfoLayer::Cell>> CoarseInfoLayer::sortedCells()
    const {
  std::vector<std::pair<std::uint64_t, Cell>> coded;
  coded.reserve(cells_.size());
  for (const auto& [index, cell] : cells_) coded.emplace_back(CodeOf(index), cell);
  std::sort(coded.begin(), coded.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<Eigen::Vector3i, Cell>> out;
  out.reserve(coded.size());
  for (const auto& [code, cell] : coded) out.emplace_back(CellOfCode(code), cell);
  return out;
}

}  // namespace asu::occupancy
