#include "asu_sim/wheel_odometry.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace asu::sim {

Status OdometryNoiseConfig::validate() const {
  if (!std::isfinite(wheel_noise_fraction) || wheel_noise_fraction < 0.0 ||
      wheel_noise_fraction >= 1.0) {
    return Status::Error("wheel_noise_fraction must be in [0, 1), got " +
                         std::to_string(wheel_noise_fraction));
  }
  if (!std::isfinite(yaw_drift_radps)) {
    return Status::Error("yaw_drift_radps must be finite");
  }
  if (!std::isfinite(scale_error_fraction) || std::abs(scale_error_fraction) >= 1.0) {
    return Status::Error("scale_error_fraction must be in (-1, 1), got " +
                         std::to_string(scale_error_fraction));
  }
  return Status::Ok();
}

WheelOdometry::WheelOdometry(double wheel_radius_m, double wheel_separation_m,
                             const OdometryNoiseConfig& noise)
    : wheel_radius_m_(wheel_radius_m),
      wheel_separation_m_(wheel_separation_m),
      noise_(noise),
      rng_(noise.seed) {
  if (!std::isfinite(wheel_radius_m) || wheel_radius_m <= 0.0) {
    throw std::invalid_argument("WheelOdometry: wheel_radius_m must be finite and > 0");
  }
  if (!std::isfinite(wheel_separation_m) || wheel_separation_m <= 0.0) {
    throw std::invalid_argument("WheelOdometry: wheel_separation_m must be finite and > 0");
  }
  const Status status = noise.validate();
  if (!status.ok()) throw std::invalid_argument("WheelOdometry: " + status.message());
}

void WheelOdometry::reset(const Pose2d& pose, double left_angle_rad, double right_angle_rad) {
  pose_ = pose;
  last_left_rad_ = left_angle_rad;
  last_right_rad_ = right_angle_rad;
  has_time_ = false;
  v_mps_ = 0.0;
  w_radps_ = 0.0;
}

double WheelOdometry::noiseFactor() {
  // No draw without noise, so zero noise is exact dead reckoning.
  const double random =
      noise_.wheel_noise_fraction > 0.0 ? noise_.wheel_noise_fraction * normal_(rng_) : 0.0;
  return (1.0 + random) * (1.0 + noise_.scale_error_fraction);
}

bool WheelOdometry::update(double time_s, double left_angle_rad, double right_angle_rad) {
  if (!std::isfinite(time_s) || !std::isfinite(left_angle_rad) || !std::isfinite(right_angle_rad)) {
    return false;
  }
  const double left_m = (left_angle_rad - last_left_rad_) * wheel_radius_m_ * noiseFactor();
  const double right_m = (right_angle_rad - last_right_rad_) * wheel_radius_m_ * noiseFactor();
  const double dt_s = has_time_ ? time_s - last_time_s_ : 0.0;
  const double distance_m = 0.5 * (left_m + right_m);
  double dyaw_rad = (right_m - left_m) / wheel_separation_m_;
  if (dt_s > 0.0) dyaw_rad += noise_.yaw_drift_radps * dt_s;
  const double mid_yaw_rad = pose_.yaw_rad + 0.5 * dyaw_rad;
  pose_.x_m += distance_m * std::cos(mid_yaw_rad);
  pose_.y_m += distance_m * std::sin(mid_yaw_rad);
  pose_.yaw_rad = WrapAngle(pose_.yaw_rad + dyaw_rad);
  if (dt_s > 0.0) {
    v_mps_ = distance_m / dt_s;
    w_radps_ = dyaw_rad / dt_s;
  }
  last_left_rad_ = left_angle_rad;
  last_right_rad_ = right_angle_rad;
  last_time_s_ = time_s;
  has_time_ = true;
  return true;
}

}  // namespace asu::sim
