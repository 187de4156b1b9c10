// Reads the fusion node's private parameters into the core configs. Parameter names are the
// config field names (~voxel_size_m, ~max_blocks, ...) so that a validate() message names the
// parameter. A bad value stops the node at start-up.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "asu_core/status.h"
#include "asu_fusion/mesh_extractor.h"
#include "asu_fusion/tsdf_config.h"

namespace asu::fusion {

enum class SyncPolicy { kApproximate, kExact };

struct FusionNodeParams {
  TsdfConfig tsdf;  // ~truncation_distance_m defaults to 3 * ~voxel_size_m
  MeshConfig mesh;  // ~mesh_min_weight
  std::string map_frame = "map";
  double tf_timeout_s = 0.1;  // how long to wait for map <- camera at the image stamp
  SyncPolicy sync_policy = SyncPolicy::kApproximate;  // ~sync_policy: "approximate" | "exact"
  int sync_queue_size = 10;
  double mesh_period_s = 1.0;    // mesh and surface points are re-published at most this often
  double status_period_s = 1.0;  // fusion_status also on a timer, so a silent input is visible
};

// Fills params from the private node handle; returns an error naming the parameter.
Status LoadFusionNodeParams(const ros::NodeHandle& nh_private, FusionNodeParams* params);

}  // namespace asu::fusion
