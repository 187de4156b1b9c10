// The 2-D obstacle map: the voxel columns of the shared grid projected on the floor. A voxel is
// in the obstacle band when its centre z lies in [obstacle_min_z_m, obstacle_max_z_m] (above
// the floor, below the robot's height). A cell is occupied when an occupied voxel of its column
// is in the band, free when a known-free voxel of its column is in the band and none is
// occupied, unknown otherwise. Per-column counts are kept incrementally from voxel class
// changes; the grid grows to cover every column with a known voxel in the band. Cell (ix, iy)
// covers [ix * s, (ix + 1) * s) x [iy * s, (iy + 1) * s), as VoxelIndex x, y. The grid, its
// geometry and the distance field are asu_core's plain 2-D types (asu_core/grid_2d.h).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "asu_core/grid_2d.h"
#include "asu_occupancy/log_odds_mirror.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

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
