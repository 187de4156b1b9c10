// The health of a node that processes camera frames, on /diagnostics: one diagnostic_updater
// status "<node>: <task>" every ~diagnostic_period (ROS time, 1 s by default), with the ASU key
// convention read by the telemetry bridge (src/asu_telemetry/README.md):
//   rate_hz/frames, rate_hz/<processed>       frames received and processed per second
//   latency_ms/frame_age, latency_ms/<work>   mean over the period: now - stamp, work wall time
//   <problem key>                             cumulative count per reason ("rejected/..." or
//                                             "dropped/...")
//   frames_<processed>                        cumulative
// WARN when a frame was dropped or rejected in the period, when no frame arrived, or when the
// node's extra check says so; OK otherwise. Shared by asu_fusion and asu_occupancy.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace asu::ros_common {

struct FrameDiagnosticsConfig {
  std::string task;       // the status name, e.g. "integration"
  std::string processed;  // key part for processed frames, e.g. "integrated"
  std::string work;       // key part for the work latency, e.g. "integrate"
  std::string ok_message;
  std::vector<std::string> problem_keys;  // indexed by the node's problem enum
};

class FrameDiagnostics {
 public:
  // Adds node-specific values to a status; returns a warning message, or "" when all is well.
  using Extra = std::function<std::string(diagnostic_updater::DiagnosticStatusWrapper&)>;

  FrameDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private, FrameDiagnosticsConfig config,
                   Extra extra = nullptr);

  void frameReceived() { ++frames_received_; }
  // age_ms: ROS now minus the frame stamp when done (simulated time under /use_sim_time);
  // work_ms: wall time of the processing.
  void frameProcessed(double age_ms, double work_ms);
  // problem: index into config.problem_keys.
  void frameDropped(int problem, const std::string& message);

 private:
  void produce(diagnostic_updater::DiagnosticStatusWrapper& stat);

  FrameDiagnosticsConfig config_;
  Extra extra_;
  diagnostic_updater::Updater updater_;
  ros::Timer timer_;
  std::uint64_t frames_received_ = 0, frames_processed_ = 0;
  std::vector<std::uint64_t> problems_;
  std::string last_problem_;
  // Over the current diagnostics period.
  double age_ms_sum_ = 0.0, work_ms_sum_ = 0.0;
  std::uint64_t period_processed_ = 0;
  // At the previous status.
  ros::Time last_time_;
  std::uint64_t last_received_ = 0, last_processed_ = 0, last_problems_ = 0;
};

}  // namespace asu::ros_common
