// The bridge's own health on /diagnostics (so it reaches ASU_HEALTH like every node's): one status
// "<node>: lcm bridge" with the LCM link state, messages sent and lost per channel, and the ROS
// inputs it rejected per reason, in the ASU key convention (health_keys.h).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <array>
#include <cstdint>
#include <string>

#include "asu_telemetry/telemetry_publisher.h"

namespace asu::telemetry {

// Why the bridge refused a ROS message (rejected/<key>) or could not produce one (dropped/<key>).
enum class BridgeProblem {
  kNonFinitePose,         // rejected/non_finite_pose: odom, ground truth or tf
  kNonFiniteNbv,          // rejected/non_finite_nbv
  kNonFinitePath,         // rejected/non_finite_path
  kPlannerStageMismatch,  // rejected/planner_stage_mismatch
  kBadDiagnosticStatus,   // rejected/bad_diagnostic_status: no name, unknown level
  kBadGrid,               // rejected/bad_grid: data size or geometry
  kNoTransform,           // dropped/no_transform: map -> base_link not available for ASU_POSE
  kBadRefereeScore,       // rejected/bad_referee_score: non-finite, or counts not nested
};
constexpr int kNumBridgeProblems = 8;
const char* BridgeProblemKey(BridgeProblem p);

class BridgeDiagnostics {
 public:
  // publisher must outlive this object.
  BridgeDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private,
                    const TelemetryPublisher* publisher);

  void inputReceived() { ++inputs_; }
  void problem(BridgeProblem p) { ++problems_[static_cast<int>(p)]; }
  void emptyDiagnosticArray() { ++empty_arrays_; }
  std::uint64_t count(BridgeProblem p) const { return problems_[static_cast<int>(p)]; }
  void update() { updater_.update(); }

 private:
  void produce(diagnostic_updater::DiagnosticStatusWrapper& stat);

  diagnostic_updater::Updater updater_;
  const TelemetryPublisher* publisher_;
  std::uint64_t inputs_ = 0, empty_arrays_ = 0;
  std::array<std::uint64_t, kNumBridgeProblems> problems_{};
  ros::Time last_time_;
  std::uint64_t last_inputs_ = 0, last_rejected_ = 0;
};

}  // namespace asu::telemetry
