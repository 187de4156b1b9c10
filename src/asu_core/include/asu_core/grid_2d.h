// Plain 2-D grids on the floor (no OctoMap): the obstacle grid asu_occupancy projects from its
// map and the planner moves on, its geometry, and its distance field. Cell (ix, iy) covers
// [ix * s, (ix + 1) * s) x [iy * s, (iy + 1) * s), as VoxelIndex x, y of the shared voxel grid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "asu_core/voxel_grid.h"

namespace asu {

constexpr std::int8_t kCellUnknown = -1;  // nav_msgs/OccupancyGrid values
constexpr std::int8_t kCellFree = 0;
constexpr std::int8_t kCellOccupied = 100;

struct GridGeometry {
  double resolution_m = kDefaultVoxelSizeM;
  int min_ix = 0;  // cell index of column 0 / row 0
  int min_iy = 0;
  int width = 0;                                             // cells along x
  int height = 0;                                            // cells along y
  double originXM() const { return min_ix * resolution_m; }  // corner of cell (0, 0)
  double originYM() const { return min_iy * resolution_m; }
  // Row-major index (rows along y) of the cell holding (x, y); false outside the grid.
  bool indexOf(double x_m, double y_m, std::size_t* index) const;
};

struct ObstacleGrid {
  GridGeometry geometry;
  std::vector<std::int8_t> cells;  // row-major, kCellUnknown / kCellFree / kCellOccupied
};

struct DistanceField {
  GridGeometry geometry;
  // Metres from each cell centre to the nearest occupied cell centre (0 on obstacles); +inf
  // when the map has no obstacle. Unknown cells are not obstacles.
  std::vector<float> distance_m;
  // The distance at the cell holding (x, y); NaN outside the mapped grid.
  float distanceAtM(double x_m, double y_m) const;
};

// Exact Euclidean distance transform of the grid's occupied cells.
DistanceField DistanceFieldOf(const ObstacleGrid& grid);

}  // namespace asu
