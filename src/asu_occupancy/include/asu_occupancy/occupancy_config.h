// Configuration of the occupancy map: OctoMap's sensor model (paper Section 3.2: a hit adds
// sigma_occ = logodds(0.7) = +0.85, a miss adds sigma_free = logodds(0.4) = -0.41), clamping,
// range limits, the z bands of the frontier and obstacle layers, and the memory bound. Field
// names are the ROS parameter names.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"

namespace asu::occupancy {

// Which pixels cast a free ray. kPerEndVoxel: a coarse grid of pixels plus one pixel per
// voxel where returns end (see frame_ray_caster.h): some 20 000 rays instead of 300 000 per
// 640x480 frame, about 98% of OctoMap's free voxels per frame. kEveryPixel: every pixel casts
// its ray, exactly OcTree::insertPointCloud's free set, several times slower.
enum class FreeRayMode { kPerEndVoxel, kEveryPixel };
const char* FreeRayModeName(FreeRayMode mode);
bool FreeRayModeFromName(const std::string& name, FreeRayMode* mode);  // false when unknown

struct OccupancyConfig {
  double voxel_size_m = kDefaultVoxelSizeM;  // the shared grid (ARCHITECTURE.md habit 9)
  double prob_hit = 0.7;                     // log-odds +0.847 per hit
  double prob_miss = 0.4;                    // log-odds -0.405 per miss
  double clamping_min_prob = 0.1192;         // OctoMap's defaults
  double clamping_max_prob = 0.971;
  // Longer returns, and +inf pixels (REP-118 "too far"), clear free space up to this range, no
  // end point.
  double max_range_m = 4.5;
  // A NaN pixel casts a free ray of this length without an end point; 0 = off. Must not exceed
  // max_range_m.
  double nan_clear_range_m = 0.0;
  FreeRayMode free_ray_mode = FreeRayMode::kPerEndVoxel;
  std::size_t max_nodes = 10000000;  // OcTree nodes; new voxels are refused beyond it
  double frontier_min_z_m = 0.1;     // frontier voxels have their centre z in this band
  double frontier_max_z_m = 2.0;
  double obstacle_min_z_m = 0.05;  // occupied voxels with centre z in this band are obstacles
  double obstacle_max_z_m = 1.2;
  // A column is free only when a voxel of the band at or below this height is known free. A
  // horizontal camera 1 m up cannot see low obstacles (a table leg) within ~1.5 m: a lower value
  // (0.3) keeps the robot out of space seen only higher up, at the price of much less space it
  // may plan through. Must lie in [obstacle_min_z_m, obstacle_max_z_m]; the default (the band's
  // top) is the plain rule.
  double obstacle_free_max_z_m = 1.2;
  // Edge of the coarse information cells (coarse_info_layer.h) in voxels: 4 -> 0.2 m cells.
  int info_cell_voxels = 4;

  // Says what is wrong, naming the field.
  Status validate() const;
};

// An empty OcTree at the configured resolution with the configured sensor model and clamping.
std::unique_ptr<octomap::OcTree> MakeOcTree(const OccupancyConfig& config);

}  // namespace asu::occupancy
