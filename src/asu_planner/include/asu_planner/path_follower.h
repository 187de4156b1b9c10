// Drives a differential-drive robot along a LatticePlan and turns the camera along the plan's
// azimuths, within the robot's limits. Called at a fixed rate with the current pose; returns the
// command (linear, angular velocity in base_link, pan target relative to the base) and the state.
// Every command is clamped: |v| <= max_linear, |w| <= max_angular, |pan| <= max_pan_rad.
//
// Driving: the robot is projected on the plan's polyline (monotone: searched forward from the
// last projection, up to lookahead_m + 1 m ahead); the carrot lies lookahead_m further along.
// Heading error above rotate_in_place_rad turns in place, else v = max_linear * cos(error)
// (scaled by distance / lookahead_m on the last lookahead_m), w = k_heading * error. Within
// goal_tolerance_m of the last pose (and near the plan's end) the final phase stops and turns
// the base (fixed-forward camera, or beyond the pan range) or the camera (pan) to the goal
// azimuth. Camera: the azimuth of the plan pose nearest to the robot (ties to the later pose, so
// that in-place turns at one spot resolve to their last azimuth); pan = azimuth - yaw, wrapped,
// clamped to +-max_pan_rad; fixed-forward: pan 0 always. Reached: in the final phase with the
// camera azimuth (yaw + measured pan) within azimuth_tolerance_rad; it then holds (v = w = 0,
// the camera on the goal azimuth) until a new plan or clear().
//
// Stuck detection: while driving, each stuck_window_s the follower compares the distance left
// along the plan (arc length from the projection plus the offset from the path; a straight-line
// goal distance would grow on plans that go around walls) with its value at the window's start;
// less than stuck_progress_m of progress is stuck. The final phase counts as stuck when it lasts
// longer than stuck_window_s + pi / max_angular (a camera or base that does not turn). Stuck: the
// update that detects it returns kStuck with a zero command; the next ones run the recovery
// (kRecovering): back off (reverse recovery_backoff_m at backoff speed, straight), rotate
// recovery_rotate_rad in place (counter-clockwise, accumulated yaw), then kRecovered with a zero
// command (the caller blacklists the target and replans). The follower never spins forever: a
// recovery that does not finish within recovery_timeout_s of the stuck report ends in kFailed.
// kRecovered and kFailed hold until setPlan() or clear(). A non-finite pose gives a zero command
// and leaves the state as it was.
#pragma once

#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_planner/lattice_planner.h"

namespace asu::planner {

struct FollowerConfig {
  double max_linear_speed_mps = 0.3;
  double max_angular_speed_radps = 0.6981;  // 40 deg/s
  double max_pan_rad = 3.14159265358979;    // the pan joint's range (wraps: full turn)
  double lookahead_m = 0.35;
  double k_heading = 1.5;
  double rotate_in_place_rad = 0.7;
  double goal_tolerance_m = 0.15;
  double azimuth_tolerance_rad = 0.15;
  double stuck_window_s = 6.0;
  double stuck_progress_m = 0.05;
  double recovery_backoff_m = 0.25;
  double recovery_backoff_speed_mps = 0.1;
  double recovery_rotate_rad = 1.57;
  double recovery_timeout_s = 15.0;
  CameraMode camera_mode = CameraMode::kPan;
  Status validate() const;
};

enum class FollowState { kIdle, kFollowing, kReached, kStuck, kRecovering, kRecovered, kFailed };
const char* FollowStateName(FollowState s);

struct FollowCommand {
  double linear_mps = 0.0;
  double angular_radps = 0.0;
  double pan_rad = 0.0;  // camera pan target relative to base_link
  FollowState state = FollowState::kIdle;
};

class PathFollower {
 public:
  explicit PathFollower(const FollowerConfig& config);  // config must validate() (asserted)

  void setPlan(const LatticePlan& plan, double now_s);  // starts following
  void clear();                                         // idle, zero command
  // pose: base_link in map; pan_rad: the current pan angle.
  FollowCommand update(const Pose2d& pose, double pan_rad, double now_s);

  FollowState state() const { return state_; }
  bool hasPlan() const { return !plan_.poses.empty(); }
  const LatticePlan& plan() const { return plan_; }
  // Index of the plan pose nearest to the robot at the last update (progress along the plan).
  std::size_t progressIndex() const { return nearest_; }
  const FollowerConfig& config() const { return config_; }

 private:
  FollowCommand follow(const Pose2d& pose, double pan_rad, double now_s);
  FollowCommand recover(const Pose2d& pose, double pan_rad, double now_s);
  FollowCommand enterStuck(const Pose2d& pose, double pan_rad, double now_s);
  FollowCommand holdCommand(double pan_rad) const;  // zero velocity, camera held
  // Projects the robot on the plan (monotone along it); returns the arc length of the projection.
  double project(const Pose2d& pose);
  Eigen::Vector2d pointAtArc(double s_m) const;
  void startWindow(const Pose2d& pose, double remaining_m, double now_s);
  FollowerConfig config_;
  LatticePlan plan_;
  std::vector<double> arc_m_;  // arc length of each plan pose from the first
  FollowState state_ = FollowState::kIdle;
  std::size_t nearest_ = 0;
  std::size_t segment_ = 0;   // plan segment (pose i to i + 1) the robot was last projected on
  bool final_phase_ = false;  // within the goal tolerance: only turning toward the goal azimuth
  double final_start_s_ = 0.0;
  // Stuck detection window (goal distance: remaining arc length along the plan).
  bool window_valid_ = false;
  double window_start_s_ = 0.0, window_goal_distance_m_ = 0.0;
  Pose2d window_pose_;
  // Recovery.
  int recovery_phase_ = 0;
  double recovery_start_s_ = 0.0;
  Pose2d recovery_pose_;
  double recovery_last_yaw_rad_ = 0.0, recovery_rotated_rad_ = 0.0;
};

}  // namespace asu::planner
