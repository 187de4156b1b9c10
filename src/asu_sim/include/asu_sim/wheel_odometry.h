// Odometry integrated from the wheel angles, with configurable noise and drift: the robot's
// noisy pose estimate (the paper's), beside the exact ground truth. Seeded.
#pragma once

#include <cstdint>
#include <random>

#include "asu_core/status.h"
#include "asu_core/transform.h"

namespace asu::sim {

struct OdometryNoiseConfig {
  double wheel_noise_fraction = 0.01;  // sigma of each wheel increment, as a fraction of it
  double yaw_drift_radps = 0.0005;     // constant gyro-like yaw drift
  double scale_error_fraction = 0.0;   // systematic wheel radius error (0.01 = 1 %)
  std::uint64_t seed = 7;
  Status validate() const;
};

class WheelOdometry {
 public:
  WheelOdometry(double wheel_radius_m, double wheel_separation_m, const OdometryNoiseConfig& noise);
  void reset(const Pose2d& pose, double left_angle_rad, double right_angle_rad);
  // Integrates the wheel angles reached at time_s.
  void update(double time_s, double left_angle_rad, double right_angle_rad);
  const Pose2d& pose() const { return pose_; }
  double linearVelocityMps() const { return v_mps_; }
  double angularVelocityRadps() const { return w_radps_; }

 private:
  double wheel_radius_m_, wheel_separation_m_;
  OdometryNoiseConfig noise_;
  std::mt19937_64 rng_;
  Pose2d pose_;
  double last_left_rad_ = 0, last_right_rad_ = 0, last_time_s_ = 0;
  double v_mps_ = 0, w_radps_ = 0;
};

}  // namespace asu::sim
