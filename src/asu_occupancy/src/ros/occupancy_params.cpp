#include "asu_occupancy/ros/occupancy_params.h"

#include <cmath>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::occupancy {
namespace {

using ros_common::ReadCountParam;
using ros_common::ReadParam;


bool NonNegativeFinite(double v) { return v >= 0.0 && std::isfinite(v); }

}  // namespace

Status LoadOccupancyNodeParams(const ros::NodeHandle& nh, OccupancyNodeParams* p) {
  std::string e;
  OccupancyConfig& m = p->map;
  std::string free_ray_mode = FreeRayModeName(m.free_ray_mode);
  const bool ok = ReadParam(nh, "voxel_size_m", &m.voxel_size_m, &e) &&
                  ReadParam(nh, "prob_hit", &m.prob_hit, &e) &&
                  ReadParam(nh, "prob_miss", &m.prob_miss, &e) &&
                  ReadParam(nh, "clamping_min_prob", &m.clamping_min_prob, &e) &&
                  ReadParam(nh, "clamping_max_prob", &m.clamping_max_prob, &e) &&
                  ReadParam(nh, "max_range_m", &m.max_range_m, &e) &&
                  ReadParam(nh, "nan_clear_range_m", &m.nan_clear_range_m, &e) &&
                  ReadParam(nh, "free_ray_mode", &free_ray_mode, &e) &&
                  ReadCountParam(nh, "max_nodes", &m.max_nodes, &e) &&
                  ReadParam(nh, "frontier_min_z_m", &m.frontier_min_z_m, &e) &&
                  ReadParam(nh, "frontier_max_z_m", &m.frontier_max_z_m, &e) &&
                  ReadParam(nh, "obstacle_min_z_m", &m.obstacle_min_z_m, &e) &&
                  ReadParam(nh, "obstacle_max_z_m", &m.obstacle_max_z_m, &e) &&
                  ReadParam(nh, "obstacle_free_max_z_m", &m.obstacle_free_max_z_m, &e) &&
                  ReadParam(nh, "info_cell_voxels", &m.info_cell_voxels, &e) &&
                  ReadParam(nh, "map_frame", &p->map_frame, &e) &&
                  ReadParam(nh, "map_publish_rate_hz", &p->map_publish_rate_hz, &e) &&
                  ReadParam(nh, "octomap_publish_rate_hz", &p->octomap_publish_rate_hz, &e) &&
                  ReadParam(nh, "tf_timeout_s", &p->tf_timeout_s, &e) &&
                  ReadParam(nh, "max_frame_age_s", &p->max_frame_age_s, &e) &&
                  ReadParam(nh, "queue_size", &p->queue_size, &e);
  if (!ok) return Status::Error(e);
  if (!FreeRayModeFromName(free_ray_mode, &m.free_ray_mode)) {
    return Status::Error("parameter ~free_ray_mode: unknown mode '" + free_ray_mode +
                         "' (per_end_voxel, every_pixel)");
  }
  // The config's field names are the parameter names.
  if (Status s = m.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (p->map_frame.empty()) return Status::Error("parameter ~map_frame must not be empty");
  if (!(p->map_publish_rate_hz > 0.0 && p->map_publish_rate_hz <= 100.0)) {
    return Status::Error("parameter ~map_publish_rate_hz must be in (0, 100]");
  }
  if (!(NonNegativeFinite(p->octomap_publish_rate_hz) && p->octomap_publish_rate_hz <= 100.0)) {
    return Status::Error("parameter ~octomap_publish_rate_hz must be in [0, 100] (0 = off)");
  }
  if (!(NonNegativeFinite(p->tf_timeout_s) && p->tf_timeout_s <= 10.0)) {
    return Status::Error("parameter ~tf_timeout_s must be in [0, 10] s");
  }
  if (!NonNegativeFinite(p->max_frame_age_s)) {
    return Status::Error("parameter ~max_frame_age_s must be >= 0 (0 = no limit)");
  }
  if (p->queue_size < 1 || p->queue_size > 100) {
    return Status::Error("parameter ~queue_size must be in [1, 100]");
  }
  return Status::Ok();
}

}  // namespace asu::occupancy
