#include "asu_fusion/tsdf_config.h"

#include <cmath>
#include <string>

namespace asu::fusion {

TsdfConfig TsdfConfig::ForVoxelSize(double voxel_size_m) {
  TsdfConfig config;
  config.voxel_size_m = voxel_size_m;
  config.truncation_distance_m = 3.0 * voxel_size_m;
  return config;
}

Status TsdfConfig::validate() const {
  if (!(voxel_size_m >= 0.001 && voxel_size_m <= 1.0)) {
    return Status::Error("voxel_size_m must be in [0.001, 1] m");
  }
  if (block_size_voxels < 2 || block_size_voxels > 32) {
    return Status::Error("block_size_voxels must be in [2, 32]");
  }
  if (!(truncation_distance_m >= voxel_size_m) || !std::isfinite(truncation_distance_m)) {
    return Status::Error("truncation_distance_m must be finite and at least one voxel (" +
                         std::to_string(voxel_size_m) + " m)");
  }
  if (!(max_weight >= 1.0) || !std::isfinite(max_weight)) {
    return Status::Error("max_weight must be finite and >= 1");
  }
  if (!(min_depth_m > 0.0) || !std::isfinite(min_depth_m)) {
    return Status::Error("min_depth_m must be positive");
  }
  if (!(max_depth_m > min_depth_m) || !std::isfinite(max_depth_m)) {
    return Status::Error("max_depth_m must be finite and greater than min_depth_m");
  }
  if (max_blocks == 0) return Status::Error("max_blocks must be >= 1");
  return Status::Ok();
}

}  // namespace asu::fusion
