// The bridge node's private parameters. A wrong type, an unknown channel under ~max_rate_hz or an
// impossible value is an error naming the parameter, and stops the node at start-up.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "asu_core/status.h"
#include "asu_telemetry/telemetry_publisher.h"

namespace asu::telemetry {

inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

struct BridgeParams {
  std::string lcm_url = kDefaultLcmUrl;  // ~lcm_url; ttl=0 keeps the traffic on this host
  PublisherConfig publisher;      // ~channel_prefix, ~max_rate_hz/<channel>, ~lcm_retry_period_s
  std::string map_frame = "map";  // ASU_POSE is map -> base_link from tf
  std::string base_frame = "base_link";
  std::string pan_frame = "camera_pan_link";  // its yaw in base_frame is the camera pan
  int max_path_poses = 200;                   // ASU_PATH carries at most this many poses
};

Status LoadBridgeParams(const ros::NodeHandle& nh_private, BridgeParams* params);

}  // namespace asu::telemetry
