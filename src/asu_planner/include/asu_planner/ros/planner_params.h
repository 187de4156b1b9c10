// Reads the planner node's private parameters into ExplorationConfig and the node's own
// settings. Names (README.md table): ~objective, ~path, ~camera, ~alpha, ~beta, ... Bad values
// stop the node at start-up with a message naming the parameter.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "asu_core/status.h"
#include "asu_planner/exploration_planner.h"

namespace asu::planner {

struct PlannerNodeParams {
  ExplorationConfig planner;
  double control_rate_hz = 10.0;  // follower and state machine, in ROS (sim) time
  double tf_timeout_s = 0.5;      // a robot pose older than this (vs now) is stale
  double vsf_publish_min_period_s = 1.0;
  std::string map_frame = "map", base_frame = "base_link", pan_frame = "camera_pan_link";
};

Status LoadPlannerNodeParams(const ros::NodeHandle& nh_private, PlannerNodeParams* params);

}  // namespace asu::planner
