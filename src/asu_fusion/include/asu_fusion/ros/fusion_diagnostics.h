// The fusion node's health on /diagnostics: asu_ros_common's FrameDiagnostics (status
// "<node>: integration", keys rate_hz/frames, rate_hz/integrated, latency_ms/frame_age,
// latency_ms/integrate, the problem counts below, frames_integrated) plus blocks and max_blocks,
// and a warning when the volume is full.
#pragma once

#include <ros/ros.h>

#include <cstddef>
#include <string>

#include "asu_ros_common/ros/frame_diagnostics.h"

namespace asu::fusion {

// Why a frame did not reach the volume. Rejected: the frame itself is malformed; dropped: it is
// fine but cannot be used now (no transform at its stamp).
enum class FrameProblem {
  kBadCameraInfo,      // rejected/bad_camera_info
  kSizeMismatch,       // rejected/size_mismatch
  kBadEncoding,        // rejected/bad_encoding
  kNoValidDepth,       // rejected/no_valid_depth
  kIntegrationFailed,  // rejected/integration_failed
  kNoTransform,        // dropped/no_transform
};

class FusionDiagnostics {
 public:
  FusionDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private);

  void frameReceived() { frames_.frameReceived(); }
  // age_ms: ROS now minus the image stamp when integration finished (simulated time under
  // /use_sim_time); integrate_ms: wall time of the integration.
  void frameIntegrated(double age_ms, double integrate_ms) {
    frames_.frameProcessed(age_ms, integrate_ms);
  }
  void frameDropped(FrameProblem problem, const std::string& message) {
    frames_.frameDropped(static_cast<int>(problem), message);
  }
  void setBlocks(std::size_t num_blocks, std::size_t max_blocks) {
    num_blocks_ = num_blocks;
    max_blocks_ = max_blocks;
  }

 private:
  std::size_t num_blocks_ = 0, max_blocks_ = 0;
  ros_common::FrameDiagnostics frames_;  // last: its callback reads the members above
};

}  // namespace asu::fusion
