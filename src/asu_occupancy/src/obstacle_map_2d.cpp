#include "asu_occupancy/obstacle_map_2d.h"

#include <algorithm>
#include <limits>

#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

constexpr int kGrowMarginCells = 32;  // grow in steps, not a column at a time

std::int8_t CellValue(std::uint16_t occupied, std::uint16_t free) {
  if (occupied > 0) return kCellOccupied;
  return free > 0 ? kCellFree : kCellUnknown;
}

}  // namespace

ObstacleColumns::ObstacleColumns(const OccupancyConfig& config) {
  geometry_.resolution_m = config.voxel_size_m;
  const double s = config.voxel_size_m;
  min_key_z_ = static_cast<int>(std::ceil(config.obstacle_min_z_m / s - 0.5)) + kKeyOffset;
  max_key_z_ = static_cast<int>(std::floor(config.obstacle_max_z_m / s - 0.5)) + kKeyOffset;
  free_max_key_z_ = static_cast<int>(std::floor(config.obstacle_free_max_z_m / s - 0.5)) + kKeyOffset;
}

ObstacleColumns::Counts* ObstacleColumns::countsAt(int ix, int iy) {
  GridGeometry& g = geometry_;
  const bool inside = g.width > 0 && ix >= g.min_ix && iy >= g.min_iy && ix < g.min_ix + g.width &&
                      iy < g.min_iy + g.height;
  if (!inside) {
    GridGeometry grown = g;
    if (g.width == 0) {
      grown.min_ix = ix - kGrowMarginCells;
      grown.min_iy = iy - kGrowMarginCells;
      grown.width = grown.height = 2 * kGrowMarginCells + 1;
    } else {
      grown.min_ix = std::min(g.min_ix, ix - kGrowMarginCells);
      grown.min_iy = std::min(g.min_iy, iy - kGrowMarginCells);
      const int max_ix = std::max(g.min_ix + g.width - 1, ix + kGrowMarginCells);
      const int max_iy = std::max(g.min_iy + g.height - 1, iy + kGrowMarginCells);
      grown.width = max_ix - grown.min_ix + 1;
      grown.height = max_iy - grown.min_iy + 1;
    }
    std::vector<Counts> counts(static_cast<std::size_t>(grown.width) * grown.height);
    for (int y = 0; y < g.height; ++y) {
      std::copy_n(counts_.begin() + static_cast<std::size_t>(y) * g.width, g.width,
                  counts.begin() +
                      static_cast<std::size_t>(y + g.min_iy - grown.min_iy) * grown.width +
                      (g.min_ix - grown.min_ix));
    }
    counts_.swap(counts);
    g = grown;
  }
  return &counts_[static_cast<std::size_t>(iy - g.min_iy) * g.width + (ix - g.min_ix)];
}

void ObstacleColumns::onClassChange(const octomap::OcTreeKey& key, VoxelClass before,
                                    VoxelClass after) {
  if (!inBand(key) || before == after) return;
  Counts* c =
      countsAt(static_cast<int>(key[0]) - kKeyOffset, static_cast<int>(key[1]) - kKeyOffset);
  // Free voxels count only low in the band (obstacle_free_max_z_m).
  const bool low = key[2] <= free_max_key_z_;
  if (before == VoxelClass::kOccupied) --c->occupied;
  if (before == VoxelClass::kFree && low) --c->free;
  if (after == VoxelClass::kOccupied) ++c->occupied;
  if (after == VoxelClass::kFree && low) ++c->free;
}

std::int8_t ObstacleColumns::cell(int ix, int iy) const {
  const GridGeometry& g = geometry_;
  if (ix < g.min_ix || iy < g.min_iy || ix >= g.min_ix + g.width || iy >= g.min_iy + g.height) {
    return kCellUnknown;
  }
  const Counts& c = counts_[static_cast<std::size_t>(iy - g.min_iy) * g.width + (ix - g.min_ix)];
  return CellValue(c.occupied, c.free);
}

ObstacleGrid ObstacleColumns::grid() const {
  ObstacleGrid grid;
  grid.geometry = geometry_;
  grid.cells.resize(counts_.size());
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    grid.cells[i] = CellValue(counts_[i].occupied, counts_[i].free);
  }
  return grid;
}

}  // namespace asu::occupancy
