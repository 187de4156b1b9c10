// Ground truth for evaluation: the surface voxels of a scene on the shared grid (0.05 m default,
// aligned to the map origin) with the class and instance seen there. Where several objects share a
// voxel, furniture wins over structure (wall, floor, ceiling), then the larger-area triangle.
#pragma once

#include <string>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct LabeledVoxel {
  VoxelIndex index;
  ClassId class_id;
  InstanceId instance_id;
};

struct GroundTruthGrid {
  double voxel_size_m = kDefaultVoxelSizeM;
  std::vector<LabeledVoxel> voxels;  // sorted by (z, y, x) index, unique
};

GroundTruthGrid ComputeGroundTruth(const Scene& scene, double voxel_size_m = kDefaultVoxelSizeM);

// PLY (binary little endian): element voxel with int x y z, ushort class_id instance_id, and
// a "comment voxel_size_m S" line. Readable by any PLY reader.
Status SaveGroundTruthPly(const GroundTruthGrid& grid, const std::string& path);
Status LoadGroundTruthPly(const std::string& path, GroundTruthGrid* grid);

}  // namespace asu::sim
