// Reads the occupancy node's private parameters. Map parameters have the OccupancyConfig field
// names (~voxel_size_m, ~max_range_m, ...); a wrong type or an impossible value is an error that
// names the parameter, and stops the node at start-up.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "asu_core/status.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

struct OccupancyNodeParams {
  OccupancyConfig map;
  std::string map_frame = "map";
  double map_publish_rate_hz = 2.0;  // obstacle_map, obstacle_distance, frontiers, occupancy_info
  double octomap_publish_rate_hz = 0.5;  // octomap_binary; 0 = only on request (save_octomap)
  double tf_timeout_s = 0.1;             // wait for map <- camera at the frame's stamp
  double max_frame_age_s = 1.0;          // older frames are dropped as stale; 0 = no limit
  // Per input topic: a second of frames at 30 Hz (as ~max_frame_age_s), so a busy moment (a
  // semantic update on the other core) delays frames instead of losing them unseen in the queue.
  int queue_size = 30;
};

Status LoadOccupancyNodeParams(const ros::NodeHandle& nh_private, OccupancyNodeParams* params);

}  // namespace asu::occupancy
