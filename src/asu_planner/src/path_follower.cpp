#include "asu_planner/path_follower.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace asu::planner {
namespace {

// How far ahead of the last projection the follower looks for the robot on the plan: beyond the
// carrot, but not so far that a path folding back on itself captures it early.
constexpr double kSearchBeyondLookaheadM = 1.0;
constexpr double kBackoffToleranceM = 0.01;
constexpr double kRotateToleranceRad = 0.02;

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

const char* FollowStateName(FollowState s) {
  switch (s) {
    case FollowState::kIdle:
      return "idle";
    case FollowState::kFollowing:
      return "following";
    case FollowState::kReached:
      return "reached";
    case FollowState::kStuck:
      return "stuck";
    case FollowState::kRecovering:
      return "recovering";
    case FollowState::kRecovered:
      return "recovered";
    case FollowState::kFailed:
      return "failed";
  }
  return "unknown";
}

Status FollowerConfig::validate() const {
  if (!Positive(max_linear_speed_mps)) return Status::Error("max_linear_speed_mps must be > 0");
  if (!Positive(max_angular_speed_radps)) {
    return Status::Error("max_angular_speed_radps must be > 0");
  }
  if (!(max_pan_rad >= 0.0 && max_pan_rad <= M_PI + 1e-6)) {
    return Status::Error("max_pan_rad must be in [0, pi]");
  }
  if (!Positive(lookahead_m)) return Status::Error("lookahead_m must be > 0");
  if (!Positive(k_heading)) return Status::Error("k_heading must be > 0");
  if (!(rotate_in_place_rad > 0.0 && rotate_in_place_rad <= M_PI)) {
    return Status::Error("rotate_in_place_rad must be in (0, pi]");
  }
  if (!Positive(goal_tolerance_m)) return Status::Error("goal_tolerance_m must be > 0");
  if (!Positive(azimuth_tolerance_rad)) return Status::Error("azimuth_tolerance_rad must be > 0");
  if (!Positive(stuck_window_s)) return Status::Error("stuck_window_s must be > 0");
  if (!Positive(stuck_progress_m)) return Status::Error("stuck_progress_m must be > 0");
  if (!(std::isfinite(recovery_backoff_m) && recovery_backoff_m >= 0.0)) {
    return Status::Error("recovery_backoff_m must be >= 0");
  }
  if (!Positive(recovery_backoff_speed_mps) || recovery_backoff_speed_mps > max_linear_speed_mps) {
    return Status::Error("recovery_backoff_speed_mps must be in (0, max_linear_speed_mps]");
  }
  if (!(std::isfinite(recovery_rotate_rad) && recovery_rotate_rad >= 0.0 &&
        recovery_rotate_rad <= 2.0 * M_PI)) {
    return Status::Error("recovery_rotate_rad must be in [0, 2 pi]");
  }
  if (!Positive(recovery_timeout_s)) return Status::Error("recovery_timeout_s must be > 0");
  return Status::Ok();
}

PathFollower::PathFollower(const FollowerConfig& config) : config_(config) {
  assert(config_.validate().ok());
}

void PathFollower::setPlan(const LatticePlan& plan, double now_s) {
  clear();
  if (plan.poses.empty()) return;
  plan_ = plan;
  arc_m_.assign(plan_.poses.size(), 0.0);
  for (std::size_t i = 1; i < plan_.poses.size(); ++i) {
    const auto& a = plan_.poses[i - 1];
    const auto& b = plan_.poses[i];
    arc_m_[i] = arc_m_[i - 1] + std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  }
  state_ = FollowState::kFollowing;
  window_start_s_ = now_s;
}

void PathFollower::clear() {
  plan_ = LatticePlan();
  arc_m_.clear();
  state_ = FollowState::kIdle;
  nearest_ = segment_ = 0;
  final_phase_ = false;
  window_valid_ = false;
  recovery_phase_ = 0;
}

FollowCommand PathFollower::update(const Pose2d& pose, double pan_rad, double now_s) {
  // Holding still keeps the camera where it is (fixed-forward: centred).
  FollowCommand cmd = holdCommand(pan_rad);
  const bool forward = config_.camera_mode == CameraMode::kFixedForward;
  const bool valid = std::isfinite(pose.x_m) && std::isfinite(pose.y_m) &&
                     std::isfinite(pose.yaw_rad) && std::isfinite(now_s);
  if (valid && !plan_.poses.empty()) {
    switch (state_) {
      case FollowState::kFollowing:
        cmd = follow(pose, pan_rad, now_s);
        break;
      case FollowState::kStuck:
      case FollowState::kRecovering:
        cmd = recover(pose, pan_rad, now_s);
        break;
      case FollowState::kReached: {
        // Keep looking at the goal view.
        const double az = plan_.poses.back().azimuth_rad;
        if (!forward) cmd.pan_rad = WrapAngle(az - pose.yaw_rad);
        break;
      }
      default:
        break;
    }
  }
  // Data errors (a NaN pose) give a zero command and leave the state as it was.
  cmd.state = state_;
  cmd.linear_mps =
      std::clamp(cmd.linear_mps, -config_.max_linear_speed_mps, config_.max_linear_speed_mps);
  cmd.angular_radps = std::clamp(cmd.angular_radps, -config_.max_angular_speed_radps,
                                 config_.max_angular_speed_radps);
  cmd.pan_rad = std::clamp(cmd.pan_rad, -config_.max_pan_rad, config_.max_pan_rad);
  return cmd;
}

double PathFollower::project(const Pose2d& pose) {
  const auto& poses = plan_.poses;
  const Eigen::Vector2d r(pose.x_m, pose.y_m);
  if (poses.size() == 1) return 0.0;
  const double horizon = arc_m_[segment_] + config_.lookahead_m + kSearchBeyondLookaheadM;
  double best_d = std::numeric_limits<double>::infinity(), best_s = arc_m_[segment_];
  std::size_t best_seg = segment_;
  for (std::size_t i = segment_; i + 1 < poses.size() && arc_m_[i] <= horizon; ++i) {
    const Eigen::Vector2d a(poses[i].x_m, poses[i].y_m), b(poses[i + 1].x_m, poses[i + 1].y_m);
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((r - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - r).norm();
    if (d <= best_d) {  // ties go to the later segment: progress past zero-length turns
      best_d = d;
      best_s = arc_m_[i] + t * std::sqrt(len2);
      best_seg = i;
    }
  }
  segment_ = best_seg;
  // Nearest pose (the camera follows its azimuth); ties go to the later pose, so that a group of
  // in-place turns at one spot resolves to its last azimuth.
  double best_pose_d = std::numeric_limits<double>::infinity();
  std::size_t best_pose = nearest_;
  for (std::size_t i = nearest_; i < poses.size() && arc_m_[i] <= horizon; ++i) {
    const double d = std::hypot(poses[i].x_m - pose.x_m, poses[i].y_m - pose.y_m);
    if (d <= best_pose_d) {
      best_pose_d = d;
      best_pose = i;
    }
  }
  nearest_ = best_pose;
  return best_s;
}

Eigen::Vector2d PathFollower::pointAtArc(double s_m) const {
  const auto& poses = plan_.poses;
  if (s_m >= arc_m_.back()) return {poses.back().x_m, poses.back().y_m};
  const std::size_t i =
      std::upper_bound(arc_m_.begin(), arc_m_.end(), s_m) - arc_m_.begin();  // arc_m_[i] > s_m
  const double len = arc_m_[i] - arc_m_[i - 1];
  const double t = len > 0.0 ? (s_m - arc_m_[i - 1]) / len : 1.0;
  return {poses[i - 1].x_m + t * (poses[i].x_m - poses[i - 1].x_m),
          poses[i - 1].y_m + t * (poses[i].y_m - poses[i - 1].y_m)};
}

void PathFollower::startWindow(const Pose2d& pose, double remaining_m, double now_s) {
  window_valid_ = true;
  window_start_s_ = now_s;
  window_goal_distance_m_ = remaining_m;
  window_pose_ = pose;
}

FollowCommand PathFollower::follow(const Pose2d& pose, double pan_rad, double now_s) {
  FollowCommand cmd;
  const bool forward = config_.camera_mode == CameraMode::kFixedForward;
  const LatticePose& goal = plan_.poses.back();
  const double s_robot = project(pose);
  const Eigen::Vector2d robot(pose.x_m, pose.y_m), goal_xy(goal.x_m, goal.y_m);
  const double goal_distance = (goal_xy - robot).norm();
  const double remaining_arc = arc_m_.back() - s_robot;
  // Along-plan distance to the goal: arc left from the projection plus the offset from the path
  // (straight-line distance would grow on a plan that goes around a wall).
  const double remaining = remaining_arc + (pointAtArc(s_robot) - robot).norm();

  if (!final_phase_ && goal_distance <= config_.goal_tolerance_m &&
      remaining_arc <= config_.lookahead_m + config_.goal_tolerance_m) {
    final_phase_ = true;
    final_start_s_ = now_s;
  }
  if (final_phase_) {
    // Turn the camera (pan) or the base (fixed-forward, or beyond the pan range) to the goal.
    const double to_goal = WrapAngle(goal.azimuth_rad - pose.yaw_rad);
    const double pan =
        forward ? 0.0 : std::clamp(to_goal, -config_.max_pan_rad, config_.max_pan_rad);
    cmd.pan_rad = pan;
    cmd.angular_radps = config_.k_heading * (to_goal - pan);
    const double camera_error = WrapAngle(goal.azimuth_rad - (pose.yaw_rad + pan_rad));
    if (std::abs(camera_error) <= config_.azimuth_tolerance_rad) {
      state_ = FollowState::kReached;
      cmd.angular_radps = 0.0;
      return cmd;
    }
    // A camera or base that does not turn must not hold the robot here forever.
    const double turn_allowance_s = M_PI / config_.max_angular_speed_radps;
    if (now_s - final_start_s_ > config_.stuck_window_s + turn_allowance_s) {
      return enterStuck(pose, pan_rad, now_s);
    }
    return cmd;
  }

  if (!window_valid_) startWindow(pose, remaining, now_s);
  if (now_s - window_start_s_ >= config_.stuck_window_s) {
    const double progress = window_goal_distance_m_ - remaining;
    if (progress < config_.stuck_progress_m) {
      return enterStuck(pose, pan_rad, now_s);
    }
    startWindow(pose, remaining, now_s);
  }

  const Eigen::Vector2d carrot = pointAtArc(s_robot + config_.lookahead_m);
  const Eigen::Vector2d to_carrot = carrot - robot;
  const Eigen::Vector2d aim = to_carrot.norm() > 1e-6 ? to_carrot : goal_xy - robot;
  const double error = WrapAngle(std::atan2(aim.y(), aim.x()) - pose.yaw_rad);
  cmd.angular_radps = config_.k_heading * error;
  if (std::abs(error) <= config_.rotate_in_place_rad) {
    double v = config_.max_linear_speed_mps * std::cos(error);
    if (remaining_arc <= config_.lookahead_m) {
      v *= std::min(1.0, goal_distance / config_.lookahead_m);  // slow down for the goal
    }
    cmd.linear_mps = v;
  }
  if (!forward) {
    cmd.pan_rad = WrapAngle(plan_.poses[nearest_].azimuth_rad - pose.yaw_rad);
  }
  return cmd;
}

FollowCommand PathFollower::holdCommand(double pan_rad) const {
  FollowCommand cmd;
  const bool forward = config_.camera_mode == CameraMode::kFixedForward;
  cmd.pan_rad = forward || !std::isfinite(pan_rad) ? 0.0 : pan_rad;
  return cmd;
}

FollowCommand PathFollower::enterStuck(const Pose2d& pose, double pan_rad, double now_s) {
  // This tick reports kStuck with a zero command; the recovery starts on the next one.
  state_ = FollowState::kStuck;
  recovery_phase_ = 1;
  recovery_start_s_ = now_s;
  recovery_pose_ = pose;
  window_valid_ = false;
  return holdCommand(pan_rad);
}

FollowCommand PathFollower::recover(const Pose2d& pose, double pan_rad, double now_s) {
  FollowCommand cmd = holdCommand(pan_rad);
  state_ = FollowState::kRecovering;
  if (now_s - recovery_start_s_ > config_.recovery_timeout_s) {
    state_ = FollowState::kFailed;
    return cmd;
  }
  if (recovery_phase_ == 1) {  // back off
    const double moved = std::hypot(pose.x_m - recovery_pose_.x_m, pose.y_m - recovery_pose_.y_m);
    if (moved < config_.recovery_backoff_m - kBackoffToleranceM) {
      cmd.linear_mps = -config_.recovery_backoff_speed_mps;
      return cmd;
    }
    recovery_phase_ = 2;
    recovery_last_yaw_rad_ = pose.yaw_rad;
    recovery_rotated_rad_ = 0.0;
  }
  // Phase 2: rotate in place (accumulated, so that turns beyond pi count too).
  recovery_rotated_rad_ += std::abs(WrapAngle(pose.yaw_rad - recovery_last_yaw_rad_));
  recovery_last_yaw_rad_ = pose.yaw_rad;
  if (recovery_rotated_rad_ >= config_.recovery_rotate_rad - kRotateToleranceRad) {
    state_ = FollowState::kRecovered;
    return cmd;
  }
  cmd.angular_radps = config_.max_angular_speed_radps;
  return cmd;
}

}  // namespace asu::planner
