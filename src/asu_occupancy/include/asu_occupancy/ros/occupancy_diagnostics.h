// The occupancy node's health on /diagnostics: one diagnostic_updater status "<node>: insertion"
// every ~diagnostic_period (ROS time, 1 s by default), with the ASU key convention read by the
// telemetry bridge (src/asu_telemetry/README.md): rate_hz/<input>, latency_ms/<what>,
// dropped/<reason> and rejected/<reason> (cumulative counts).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <array>
#include <cstdint>
#include <string>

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
constexpr int kNumFrameProblems = 5;

class OccupancyDiagnostics {
 public:
  OccupancyDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private);

  void frameReceived() { ++frames_received_; }
  // age_ms: ROS now minus the image stamp once inserted (simulated time under /use_sim_time);
  // insert_ms: wall time of the insertion.
  void frameInserted(double age_ms, double insert_ms);
  void frameDropped(FrameProblem problem, const std::string& message);

 private:
  void produce(diagnostic_updater::DiagnosticStatusWrapper& stat);

  diagnostic_updater::Updater updater_;
  ros::Timer timer_;
  std::uint64_t frames_received_ = 0, frames_inserted_ = 0;
  std::array<std::uint64_t, kNumFrameProblems> problems_{};
  std::string last_problem_;
  // Over the current diagnostics period.
  double age_ms_sum_ = 0.0, insert_ms_sum_ = 0.0;
  std::uint64_t period_inserted_ = 0;
  // At the previous status.
  ros::Time last_time_;
  std::uint64_t last_received_ = 0, last_inserted_ = 0, last_problems_ = 0;
};

}  // namespace asu::occupancy
