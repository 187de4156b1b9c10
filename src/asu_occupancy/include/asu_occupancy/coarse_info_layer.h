// The occupancy map's information on a coarse grid, for the planner's information map
// (asu_planner/info_grid.h). Cell c covers the voxels [n * c, n * c + n) of the shared grid on
// each axis (n = info_cell_voxels, 4 -> 0.2 m cells; voxel index = OctoMap key - 32768, floor
// division for negative indices). Per cell:
//   known     voxels with a value in the map,
//   occupied  of those, occupied (log-odds >= 0),
//   frontier  of those, flagged by the FrontierTracker,
//   geometry_info_nats  sum over the known voxels of ExpectedGainNats (occupancy_entropy.h).
// Each voxel's gain is rounded to 2^-32 nats (kEntropyQuantumNats) and summed as an integer, so a
// cell's value does not depend on the order its voxels are visited in: an incremental layer
// equals a full recomputation exactly.
//
// Incremental: the map marks the voxels whose value, class or frontier flag may have changed;
// refresh() recomputes only the cells of marked voxels from the mirror (n^3 values per cell,
// read block by block).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>

#include "asu_core/voxel_grid.h"
#include "asu_occupancy/log_odds_mirror.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

class CoarseInfoLayer {
 public:
  struct Cell {
    std::uint16_t known = 0;
    std::uint16_t occupied = 0;
    std::uint16_t frontier = 0;
    float geometry_info_nats = 0.0f;
    bool operator==(const Cell& o) const {
      return known == o.known && occupied == o.occupied && frontier == o.frontier &&
             geometry_info_nats == o.geometry_info_nats;
    }
    bool operator!=(const Cell& o) const { return !(*this == o); }
  };
  using CellMap = std::unordered_map<Eigen::Vector3i, Cell, IndexHash>;

  // config must pass validate() (asserted); the sensor model and clamping are taken from it with
  // OctoMap's float conversion, the values the map's tree uses.
  explicit CoarseInfoLayer(const OccupancyConfig& config);

  // The cell of this voxel is to be recomputed at the next refresh().
  void markVoxel(const octomap::OcTreeKey& key);
  // markVoxel for the voxel and its 6 neighbours (for a voxel that became known: the neighbours'
  // frontier flags may have changed); neighbours inside the voxel's own cell cost nothing.
  void markVoxelAndNeighbours(const octomap::OcTreeKey& key);

  // Recomputes every marked cell from the mirror (values and frontier bits).
  void refresh(const LogOddsMirror& mirror);

  // Cells with at least one known voxel.
  const CellMap& cells() const { return cells_; }
  const Cell* find(const Eigen::Vector3i& cell) const;
  // Cells whose Cell changed (or that vanished) since the last call, sorted by (x, y, z), unique.
  std::vector<Eigen::Vector3i> takeChanged();

  int cellVoxels() const { return cell_voxels_; }
  Eigen::Vector3i cellOfKey(const octomap::OcTreeKey& key) const;
  // Every cell, sorted by (x, y, z): the deterministic order of a message.
  std::vector<std::pair<Eigen::Vector3i, Cell>> sortedCells() const;

  // The cell computed from scratch from the mirror (what refresh() stores); for checks.
  Cell computeCell(const Eigen::Vector3i& cell, const LogOddsMirror& mirror) const;

 private:
  // A direct-mapped cache of quantized gains by the float's bits: a map holds few distinct
  // log-odds values (sums of hits and misses between the clamps), and a gain costs some exp and
  // log calls.
  struct GainSlot {
    std::uint32_t bits = 0xFFFFFFFFu;  // a NaN pattern: never a stored (known) value
    std::int64_t quanta = 0;
  };
  static constexpr int kGainCacheBits = 12;
  static constexpr int kMarkFilterBits = 12;
  static constexpr std::uint64_t kNoCode = ~0ULL;  // no cell packs to it
  std::int64_t quantizedGain(float log_odds) const;
  void markCell(std::uint64_t code);

  int cell_voxels_;
  int cell_shift_;  // log2(cell_voxels_) when a power of two, else -1
  float hit_log_odds_, miss_log_odds_, clamp_min_, clamp_max_;
  CellMap cells_;
  std::vector<std::uint64_t> dirty_codes_;    // packed cell indices, may repeat
  std::vector<std::uint64_t> changed_codes_;  // since the last takeChanged(), may repeat
  std::vector<std::uint64_t> mark_filter_;    // codes marked since the last refresh, lossy
  mutable std::vector<GainSlot> gain_cache_;
};

// The layer as a message carries it, decoded (asu_msgs/OccupancyInfo, ros_conv).
struct OccupancyInfoData {
  double voxel_size_m = 0.0;
  int cell_voxels = 0;
  double unknown_voxel_gain_nats = 0.0;
  std::vector<std::pair<Eigen::Vector3i, CoarseInfoLayer::Cell>> cells;
};

}  // namespace asu::occupancy
