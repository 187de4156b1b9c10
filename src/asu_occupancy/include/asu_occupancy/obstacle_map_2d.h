// The 2-D obstacle map: the voxel columns of the shared grid projected on the floor. A voxel is
// in the obstacle band when its centre z lies in [obstacle_min_z_m, obstacle_max_z_m] (above
// the floor, below the robot's height). A cell is occupied when an occupied voxel of its column
// is in the band, free when a known-free voxel of its column is in the band and none is
// occupied, unknown otherwise. Per-column counts are kept incrementally from voxel class
// changes; the grid grows to cover every column with a known voxel in the band. Cell (ix, iy)
// covers [ix * s, (ix + 1) * s) x [iy * s, (iy + 1) * s), as VoxelIndex x, y.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "asu_occupancy/log_odds_mirror.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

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

class ObstacleColumns {
 public:
  explicit ObstacleColumns(const OccupancyConfig& config);

  void onClassChange(const octomap::OcTreeKey& key, VoxelClass before, VoxelClass after);
  bool inBand(const octomap::OcTreeKey& key) const {
    return key[2] >= min_key_z_ && key[2] <= max_key_z_;
  }
  std::int8_t cell(int ix, int iy) const;  // kCellUnknown outside the grid
  ObstacleGrid grid() const;
  const GridGeometry& geometry() const { return geometry_; }

 private:
  struct Counts {
    std::uint16_t occupied = 0;
    std::uint16_t free = 0;
  };
  Counts* countsAt(int ix, int iy);  // grows the grid as needed
  GridGeometry geometry_;
  std::vector<Counts> counts_;
  int min_key_z_, max_key_z_, free_max_key_z_;
};

}  // namespace asu::occupancy
