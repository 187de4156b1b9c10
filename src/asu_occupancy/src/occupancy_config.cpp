#include "asu_occupancy/occupancy_config.h"

#include <cmath>

namespace asu::occupancy {
namespace {

bool InOpenUnit(double p) { return p > 0.0 && p < 1.0; }

}  // namespace

const char* FreeRayModeName(FreeRayMode mode) {
  return mode == FreeRayMode::kEveryPixel ? "every_pixel" : "per_end_voxel";
}

bool FreeRayModeFromName(const std::string& name, FreeRayMode* mode) {
  for (FreeRayMode m : {FreeRayMode::kPerEndVoxel, FreeRayMode::kEveryPixel}) {
    if (name == FreeRayModeName(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

Status OccupancyConfig::validate() const {
  if (!(voxel_size_m >= 0.005 && voxel_size_m <= 1.0)) {
    return Status::Error("voxel_size_m must be in [0.005, 1] m");
  }
  if (!(prob_hit > 0.5 && prob_hit < 1.0)) return Status::Error("prob_hit must be in (0.5, 1)");
  if (!(prob_miss > 0.0 && prob_miss < 0.5)) return Status::Error("prob_miss must be in (0, 0.5)");
  if (!InOpenUnit(clamping_min_prob) || !(clamping_min_prob < 0.5)) {
    return Status::Error("clamping_min_prob must be in (0, 0.5)");
  }
  if (!InOpenUnit(clamping_max_prob) || !(clamping_max_prob > 0.5)) {
    return Status::Error("clamping_max_prob must be in (0.5, 1)");
  }
  if (!(max_range_m > 0.0 && max_range_m <= 50.0)) {
    return Status::Error("max_range_m must be in (0, 50] m");
  }
  if (!(nan_clear_range_m >= 0.0 && nan_clear_range_m <= max_range_m)) {
    return Status::Error("nan_clear_range_m must be in [0, max_range_m]");
  }
  if (max_nodes < 1000) return Status::Error("max_nodes must be at least 1000");
  if (!std::isfinite(frontier_min_z_m) || !std::isfinite(frontier_max_z_m) ||
      !(frontier_min_z_m < frontier_max_z_m)) {
    return Status::Error("frontier_min_z_m must be below frontier_max_z_m (both finite)");
  }
  if (!std::isfinite(obstacle_min_z_m) || !std::isfinite(obstacle_max_z_m) ||
      !(obstacle_min_z_m < obstacle_max_z_m)) {
    return Status::Error("obstacle_min_z_m must be below obstacle_max_z_m (both finite)");
  }
  // A band thinner than a voxel could hold no voxel centre.
  if (!(obstacle_free_max_z_m >= obstacle_min_z_m && obstacle_free_max_z_m <= obstacle_max_z_m)) {
    return Status::Error("obstacle_free_max_z_m must lie in [obstacle_min_z_m, obstacle_max_z_m]");
  }
  if (obstacle_max_z_m - obstacle_min_z_m < voxel_size_m) {
    return Status::Error("obstacle_max_z_m - obstacle_min_z_m must be at least voxel_size_m");
  }
  if (frontier_max_z_m - frontier_min_z_m < voxel_size_m) {
    return Status::Error("frontier_max_z_m - frontier_min_z_m must be at least voxel_size_m");
  }
  // 8^3 = 512 voxels keep a cell's counts far inside uint16.
  if (info_cell_voxels < 1 || info_cell_voxels > 8) {
    return Status::Error("info_cell_voxels must be in [1, 8]");
  }
  return Status::Ok();
}

std::unique_ptr<octomap::OcTree> MakeOcTree(const OccupancyConfig& config) {
  auto tree = std::make_unique<octomap::OcTree>(config.voxel_size_m);
  tree->setProbHit(config.prob_hit);
  tree->setProbMiss(config.prob_miss);
  tree->setClampingThresMin(config.clamping_min_prob);
  tree->setClampingThresMax(config.clamping_max_prob);
  return tree;
}

}  // namespace asu::occupancy
