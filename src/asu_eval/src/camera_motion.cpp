#include "asu_eval/camera_motion.h"

#include <algorithm>
#include <cmath>

namespace asu::semantic {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

bool Finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

Status CameraMotionConfig::validate() const {
  if (!Finite({pitch_mean_deg, pitch_sigma_deg, pitch_min_deg, pitch_max_deg, roll_sigma_deg,
               roll_max_deg, height_mean_m, height_sigma_m, height_min_m, height_max_m,
               correlation_frames})) {
    return Status::Error("camera motion: every field must be finite");
  }
  if (!(pitch_min_deg >= -60.0 && pitch_min_deg <= pitch_mean_deg &&
        pitch_mean_deg <= pitch_max_deg && pitch_max_deg <= 80.0)) {
    return Status::Error(
        "pitch_min_deg <= pitch_mean_deg <= pitch_max_deg must hold within [-60, 80] deg");
  }
  if (!(pitch_sigma_deg >= 0.0 && roll_sigma_deg >= 0.0 && height_sigma_m >= 0.0)) {
    return Status::Error("pitch_sigma_deg, roll_sigma_deg and height_sigma_m must be >= 0");
  }
  if (!(roll_max_deg >= 0.0 && roll_max_deg <= 45.0)) {
    return Status::Error("roll_max_deg must be in [0, 45] deg");
  }
  if (!(height_min_m <= height_mean_m && height_mean_m <= height_max_m && height_min_m >= -2.0 &&
        height_max_m <= 2.0)) {
    return Status::Error("height_min_m <= height_mean_m <= height_max_m must hold within [-2, 2] m");
  }
  if (!(correlation_frames >= 1.0)) return Status::Error("correlation_frames must be >= 1");
  return Status::Ok();
}

std::string CameraMotionName(const CameraMotionConfig& config) {
  return config.handheld ? "handheld" : "survey";
}

CameraMotion::CameraMotion(const CameraMotionConfig& config, std::uint64_t seed)
    : config_(config), normal_(seed ^ 0x48616E6448656C64ull) {}

Isometry3d CameraMotion::next(const Isometry3d& T_map_optical) {
  if (!config_.handheld) return T_map_optical;
  const double a = std::exp(-1.0 / config_.correlation_frames);
  const double innovation = started_ ? std::sqrt(1.0 - a * a) : 1.0;
  auto advance = [&](double e, double sigma) {
    return (started_ ? a * e : 0.0) + innovation * sigma * normal_.next();
  };
  const CameraMotionConfig& c = config_;
  pitch_e_ = std::clamp(advance(pitch_e_, c.pitch_sigma_deg), c.pitch_min_deg - c.pitch_mean_deg,
                        c.pitch_max_deg - c.pitch_mean_deg);
  roll_e_ = std::clamp(advance(roll_e_, c.roll_sigma_deg), -c.roll_max_deg, c.roll_max_deg);
  height_e_ = std::clamp(advance(height_e_, c.height_sigma_m), c.height_min_m - c.height_mean_m,
                         c.height_max_m - c.height_mean_m);
  started_ = true;
  pitch_deg_ = c.pitch_mean_deg + pitch_e_;
  roll_deg_ = roll_e_;
  height_m_ = c.height_mean_m + height_e_;
  // Optical frame: x right, y down, z forward. Turning z towards +y (down) is a rotation about
  // x by -pitch; the roll turns about the optical axis.
  Isometry3d out = T_map_optical;
  out.linear() = T_map_optical.linear() *
                 (Eigen::AngleAxisd(-pitch_deg_ * kDegToRad, Vector3d::UnitX()) *
                  Eigen::AngleAxisd(roll_deg_ * kDegToRad, Vector3d::UnitZ()))
                     .toRotationMatrix();
  out.translation().z() += height_m_;
  return out;
}

}  // namespace asu::semantic
