// The simulator node's health on /diagnostics: one diagnostic_updater status "<node>: simulator"
// every ~diagnostic_period (ROS time, 1 s by default), with the ASU key convention read by the
// telemetry bridge (src/asu_telemetry/README.md): rate_hz/<input>, latency_ms/<what>,
// dropped/<reason> and rejected/<reason> (cumulative counts). Rates are per simulated second.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace asu::sim {

class SimDiagnostics {
 public:
  SimDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private, double requested_real_time_factor);

  void cmdVelReceived() { ++cmd_vel_; }
  void panCmdReceived() { ++pan_cmd_; }
  void cmdVelRejected() { ++rejected_cmd_vel_; }
  void panCmdRejected() { ++rejected_pan_cmd_; }
  void cmdVelClamped() { ++clamped_cmd_vel_; }
  void collision(const std::string& object_name, std::uint32_t total);
  // After every simulation step: its wall time, the simulated time reached, a camera frame or not.
  // Publishes the status when it is due.
  void stepDone(double step_ms, double sim_time_s, bool camera_frame);

 private:
  void produce(diagnostic_updater::DiagnosticStatusWrapper& stat);

  diagnostic_updater::Updater updater_;
  double requested_rtf_;
  std::uint64_t cmd_vel_ = 0, pan_cmd_ = 0, rejected_cmd_vel_ = 0, rejected_pan_cmd_ = 0;
  std::uint64_t clamped_cmd_vel_ = 0, camera_frames_ = 0, collisions_ = 0;
  std::string last_collision_;
  double sim_time_s_ = 0.0;
  // Over the current diagnostics period.
  double step_ms_sum_ = 0.0;
  std::uint64_t period_steps_ = 0;
  // At the previous status.
  std::chrono::steady_clock::time_point last_wall_;
  double last_sim_time_s_ = 0.0;
  std::uint64_t last_cmd_vel_ = 0, last_pan_cmd_ = 0, last_camera_frames_ = 0;
  std::uint64_t last_rejected_ = 0, last_collisions_ = 0;
};

}  // namespace asu::sim
