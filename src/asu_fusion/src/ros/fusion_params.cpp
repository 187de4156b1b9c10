#include "asu_fusion/ros/fusion_params.h"

#include <cmath>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::fusion {

using ros_common::ReadParam;

Status LoadFusionNodeParams(const ros::NodeHandle& nh, FusionNodeParams* p) {
  std::string e;
  TsdfConfig& t = p->tsdf;
  int max_blocks = static_cast<int>(t.max_blocks);
  double min_weight = p->mesh.min_weight;
  std::string sync = p->sync_policy == SyncPolicy::kExact ? "exact" : "approximate";
  const bool ok =
      ReadParam(nh, "voxel_size_m", &t.voxel_size_m, &e) &&
      ReadParam(nh, "block_size_voxels", &t.block_size_voxels, &e) &&
      ReadParam(nh, "max_weight", &t.max_weight, &e) && ReadParam(nh, "min_depth_m", &t.min_depth_m, &e) &&
      ReadParam(nh, "max_depth_m", &t.max_depth_m, &e) && ReadParam(nh, "max_blocks", &max_blocks, &e) &&
      ReadParam(nh, "mesh_min_weight", &min_weight, &e) &&
      ReadParam(nh, "mesh_skip_truncated_corners", &p->mesh.skip_truncated_corners, &e) &&
      ReadParam(nh, "map_frame", &p->map_frame, &e) && ReadParam(nh, "tf_timeout_s", &p->tf_timeout_s, &e) &&
      ReadParam(nh, "sync_policy", &sync, &e) && ReadParam(nh, "sync_queue_size", &p->sync_queue_size, &e) &&
      ReadParam(nh, "mesh_period_s", &p->mesh_period_s, &e) &&
      ReadParam(nh, "status_period_s", &p->status_period_s, &e);
  if (!ok) return Status::Error(e);
  // The truncation follows the voxel size unless it is given.
  t.truncation_distance_m = 3.0 * t.voxel_size_m;
  if (!ReadParam(nh, "truncation_distance_m", &t.truncation_distance_m, &e)) return Status::Error(e);
  if (max_blocks <= 0) return Status::Error("parameter ~max_blocks must be >= 1");
  t.max_blocks = static_cast<std::size_t>(max_blocks);
  if (Status s = t.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (!(min_weight >= 0.0) || !std::isfinite(min_weight)) {
    return Status::Error("parameter ~mesh_min_weight must be >= 0");
  }
  p->mesh.min_weight = static_cast<float>(min_weight);
  if (sync == "approximate") {
    p->sync_policy = SyncPolicy::kApproximate;
  } else if (sync == "exact") {
    p->sync_policy = SyncPolicy::kExact;
  } else {
    return Status::Error("parameter ~sync_policy: unknown policy '" + sync +
                         "' (approximate, exact)");
  }
  if (p->map_frame.empty()) return Status::Error("parameter ~map_frame must not be empty");
  if (!(p->tf_timeout_s >= 0.0 && p->tf_timeout_s <= 10.0)) {
    return Status::Error("parameter ~tf_timeout_s must be in [0, 10]");
  }
  if (p->sync_queue_size < 1 || p->sync_queue_size > 1000) {
    return Status::Error("parameter ~sync_queue_size must be in [1, 1000]");
  }
  if (!(p->mesh_period_s > 0.0) || !std::isfinite(p->mesh_period_s)) {
    return Status::Error("parameter ~mesh_period_s must be positive");
  }
  if (!(p->status_period_s > 0.0) || !std::isfinite(p->status_period_s)) {
    return Status::Error("parameter ~status_period_s must be positive");
  }
  return Status::Ok();
}

}  // namespace asu::fusion
