// The plain OctoMap insertion of a frame, the peer of the fast inserter in tests and benchmarks:
// the frame's full-resolution point cloud (every valid pixel, no down-sampling) through
// OcTree::insertPointCloud(cloud, origin, max_range_m) with OctoMap's defaults (no lazy
// evaluation, no discretisation). NaN clearing (nan_clear_range_m > 0) has no insertPointCloud
// equivalent; then the same steps are spelled out: computeUpdate on the cloud, computeRayKeys
// for the clearing rays, hits win, updateNode for every key.
#pragma once

#include <octomap/OcTree.h>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_occupancy/depth_frame.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

// The frame as OctoMap's point cloud in the map frame (kHit and kMaxRange pixels).
octomap::Pointcloud PointCloudOf(const DepthFrame& frame, const Isometry3d& T_map_optical,
                                 const OccupancyConfig& config);

Status InsertFrameWithOctomap(const DepthFrame& frame, const Isometry3d& T_map_optical,
                              const OccupancyConfig& config, octomap::OcTree* tree);

}  // namespace asu::occupancy
