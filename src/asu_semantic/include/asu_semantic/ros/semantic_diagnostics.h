// The semantic node's health on /diagnostics: one diagnostic_updater status "<node>: labelling"
// every ~diagnostic_period (ROS time, 1 s by default), with the ASU key convention the telemetry
// bridge reads (src/asu_telemetry/README.md): rate_hz/<input>, latency_ms/<what>,
// dropped/<reason> and rejected/<reason> (cumulative counts), from the node's SemanticStatus.
#pragma once

#include <asu_msgs/SemanticStatus.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <cstdint>

namespace asu::semantic {

class SemanticDiagnostics {
 public:
  SemanticDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private);

  // The latest status (after every update or rejection).
  void setStatus(const asu_msgs::SemanticStatus& status);

 private:
  void produce(diagnostic_updater::DiagnosticStatusWrapper& stat);

  diagnostic_updater::Updater updater_;
  ros::Timer timer_;
  asu_msgs::SemanticStatus status_;
  // At the previous diagnostics status.
  ros::Time last_time_;
  std::uint64_t last_messages_ = 0, last_updates_ = 0, last_problems_ = 0;
};

}  // namespace asu::semantic
