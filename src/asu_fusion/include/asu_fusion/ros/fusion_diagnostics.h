// The fusion node's health on /diagnostics: one diagnostic_updater status "<node>: integration"
// every ~diagnostic_period (ROS time, 1 s by default), with the ASU key convention read by the
// telemetry bridge (src/asu_telemetry/README.md): rate_hz/<input>, latency_ms/<what>,
// dropped/<reason> and rejected/<reason> (cumulative counts).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <array>
#include <cstdint>
#include <string>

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
constexpr int kNumFrameProblems = 6;

class FusionDiagnostics {
 public:
  FusionDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private);

  void frameReceived() { ++frames_received_; }
  // age_ms: ROS now minus the image stamp when integration finished (simulated time under
  // /use_sim_time); integrate_ms: wall time of the integration.
  void frameIntegrated(double age_ms, double integrate_ms);
  void frameDropped(FrameProblem problem, const std::string& message);
  void setBlocks(std::size_t num_blocks, std::size_t max_blocks);

 private:
  void produce(diagnostic_updater::DiagnosticStatusWrapper& stat);

  diagnostic_updater::Updater updater_;
  ros::Timer timer_;
  std::uint64_t frames_received_ = 0, frames_integrated_ = 0;
  std::array<std::uint64_t, kNumFrameProblems> problems_{};
  std::string last_problem_;
  std::size_t num_blocks_ = 0, max_blocks_ = 0;
  // Over the current diagnostics period.
  double age_ms_sum_ = 0.0, integrate_ms_sum_ = 0.0;
  std::uint64_t period_integrated_ = 0;
  // At the previous status.
  ros::Time last_time_;
  std::uint64_t last_received_ = 0, last_integrated_ = 0, last_problems_ = 0;
};

}  // namespace asu::fusion
