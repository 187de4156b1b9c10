// Configuration of the TSDF volume and its integration. Units are in the field names; validate()
// names the offending field so that the node can report the parameter of the same name.
#pragma once

#include <cstddef>

#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"

namespace asu::fusion {

struct TsdfConfig {
  // Grid geometry (shared convention, asu_core/voxel_grid.h): voxel (i, j, k) covers
  // [i*s, (i+1)*s) in the map frame; blocks of block_size_voxels^3 voxels are aligned likewise.
  double voxel_size_m = kDefaultVoxelSizeM;
  int block_size_voxels = kDefaultBlockSizeVoxels;
  // Signed distances are clamped to [-truncation_distance_m, +truncation_distance_m]; voxels
  // farther than this behind the observed surface are never touched. 3 voxels by default.
  double truncation_distance_m = 3.0 * kDefaultVoxelSizeM;
  // Running weights saturate here, so old observations fade slowly instead of freezing the map.
  double max_weight = 100.0;
  // Depths outside [min_depth_m, max_depth_m] are not integrated (the sensor's valid range).
  double min_depth_m = 0.5;
  double max_depth_m = 4.5;
  // Memory bound: at most this many blocks are allocated; further blocks are refused.
  std::size_t max_blocks = 100000;

  // The defaults above for another voxel size, with the truncation scaled to 3 voxels.
  static TsdfConfig ForVoxelSize(double voxel_size_m);

  int voxelsPerBlock() const { return block_size_voxels * block_size_voxels * block_size_voxels; }
  double blockSizeM() const { return voxel_size_m * block_size_voxels; }

  // Says what is wrong, naming the field; Ok when the configuration is usable.
  Status validate() const;
};

}  // namespace asu::fusion
