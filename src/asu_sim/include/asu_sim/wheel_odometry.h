// Odometry integrated from the wheel angles, with configurable noise and drift: the robot's
// noisy pose estimate (the paper's), beside the exact ground truth. Seeded.
#pragma once

#include <cstdint>
#include <random>

#include "asu_core/status.h"
#include "asu_core/transform.h"

namespace asu::sim {

struct OdometryNoiseConfig {
  // Sigma of the random factor (1 + N(0, sigma)) applied to each wheel increment.
  double wheel_noise_fraction = 0.01;
  double yaw_drift_radps = 0.0005;    // constant gyro-like yaw drift
  double scale_error_fraction = 0.0;  // systematic wheel radius error (0.01 = 1 %)
  std::uint64_t seed = 7;
  Status validate() const;
};

// Dead reckoning with midpoint integration: each update turns the wheel angle increments into a
// travelled distance and a heading change, and advances the pose along the mean heading.
class WheelOdometry {
 public:
  // Throws std::invalid_argument when a dimension is not finite and > 0 or noise does not
  // validate() (a setting, checked at start-up).
  WheelOdometry(double wheel_radius_m, double wheel_separation_m, const OdometryNoiseConfig& noise);
  // Restarts the estimate at pose with the wheels at the given angles. The noise stream runs on
  // (it is seeded once, at construction), so a run with resets is still reproducible.
  void reset(const Pose2d& pose, double left_angle_rad, double right_angle_rad);
  // Integrates the wheel angles reached at time_s. Non-finite input is ignored (returns false).
  // The first update after reset has no time step: it moves the pose but leaves the velocities
  // and the yaw drift alone.
  bool update(double time_s, double left_angle_rad, double right_angle_rad);
  const Pose2d& pose() const { return pose_; }
  double linearVelocityMps() const { return v_mps_; }
  double angularVelocityRadps() const { return w_radps_; }

 private:
  double noiseFactor();

  double wheel_radius_m_, wheel_separation_m_;
  OdometryNoiseConfig noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Pose2d pose_;
  double last_left_rad_ = 0, last_right_rad_ = 0, last_time_s_ = 0;
  bool has_time_ = false;
  double v_mps_ = 0, w_radps_ = 0;
};

}  // namespace asu::sim
