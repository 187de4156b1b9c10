// The occupancy node's health on /diagnostics: asu_ros_common's FrameDiagnostics (status
// "<node>: insertion", keys rate_hz/frames, rate_hz/inserted, latency_ms/frame_age,
// latency_ms/insert, the problem counts below, frames_inserted).
#pragma once

#include <ros/ros.h>

#include <string>

#include "asu_ros_common/ros/frame_diagnostics.h"

namespace asu::occupancy {

// Why a frame did not reach the map. Rejected: the frame itself is malformed; dropped: it is
// fine but cannot be used now.
enum class FrameProblem {
  kBadImage,      // rejected/bad_image: encoding, size or intrinsics
  kNoFrameId,     // rejected/no_frame_id
  kInsertFailed,  // rejected/insert_failed
  kStale,         // dropped/stale_frame: older than ~max_frame_age_s
  kNoTransform,   // dropped/no_transform
};

class OccupancyDiagnostics {
 public:
  OccupancyDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private);

  void frameReceived() { frames_.frameReceived(); }
  // age_ms: ROS now minus the image stamp once inserted (simulated time under /use_sim_time);
  // insert_ms: wall time of the insertion.
  void frameInserted(double age_ms, double insert_ms) { frames_.frameProcessed(age_ms, insert_ms); }
  void frameDropped(FrameProblem problem, const std::string& message) {
    frames_.frameDropped(static_cast<int>(problem), message);
  }

 private:
  ros_common::FrameDiagnostics frames_;
};

}  // namespace asu::occupancy
