#include "asu_eval/pose_error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace asu::semantic {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

// splitmix64: fully specified, unlike the std:: engines' distributions.
std::uint64_t SplitMix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Status CheckSigma(double value, double max, const char* field, const char* unit) {
  if (!(value >= 0.0 && value <= max)) {
    return Status::Error(std::string(field) + " must be in [0, " + std::to_string(max) + "] " +
                         unit);
  }
  return Status::Ok();
}

}  // namespace

Status PoseErrorConfig::validate() const {
  if (Status s = CheckSigma(translation_sigma_m, 1.0, "translation_sigma_m", "m"); !s.ok()) return s;
  if (Status s = CheckSigma(vertical_sigma_m, 1.0, "vertical_sigma_m", "m"); !s.ok()) return s;
  if (Status s = CheckSigma(yaw_sigma_deg, 30.0, "yaw_sigma_deg", "deg"); !s.ok()) return s;
  if (Status s = CheckSigma(roll_pitch_sigma_deg, 30.0, "roll_pitch_sigma_deg", "deg"); !s.ok()) {
    return s;
  }
  if (!(correlation_frames >= 1.0) || !std::isfinite(correlation_frames)) {
    return Status::Error("correlation_frames must be >= 1 and finite");
  }
  if (!(bound_sigmas > 0.0 && bound_sigmas <= 10.0)) {
    return Status::Error("bound_sigmas must be in (0, 10]");
  }
  return Status::Ok();
}

bool PoseErrorConfig::enabled() const {
  return translation_sigma_m > 0.0 || vertical_sigma_m > 0.0 || yaw_sigma_deg > 0.0 ||
         roll_pitch_sigma_deg > 0.0;
}

PoseErrorModel::PoseErrorModel(const PoseErrorConfig& config, std::uint64_t seed)
    : config_(config),
      sigma_{config.translation_sigma_m,
             config.translation_sigma_m,
             config.vertical_sigma_m,
             config.roll_pitch_sigma_deg * kDegToRad,
             config.roll_pitch_sigma_deg * kDegToRad,
             config.yaw_sigma_deg * kDegToRad},
      normal_(seed) {}

SeededNormal::SeededNormal(std::uint64_t seed) : rng_(SplitMix64(&seed)) {}

double SeededNormal::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = (static_cast<double>(SplitMix64(&rng_) >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(SplitMix64(&rng_) >> 11) * 0x1.0p-53;          // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

Isometry3d PoseErrorModel::next(const Isometry3d& T_map_camera) {
  if (!config_.enabled()) return T_map_camera;
  const double a = std::exp(-1.0 / config_.correlation_frames);
  const double innovation = started_ ? std::sqrt(1.0 - a * a) : 1.0;
  for (int c = 0; c < 6; ++c) {
    const double n = normal_.next();  // drawn for every component: a fixed stream per frame
    const double e = (started_ ? a * state_[c] : 0.0) + innovation * sigma_[c] * n;
    const double bound = config_.bound_sigmas * sigma_[c];
    state_[c] = std::clamp(e, -bound, bound);
  }
  started_ = true;
  offset_.translation_m = Vector3d(state_[0], state_[1], state_[2]);
  offset_.rpy_rad = Vector3d(state_[3], state_[4], state_[5]);
  const Eigen::Matrix3d R_error =
      (Eigen::AngleAxisd(state_[5], Vector3d::UnitZ()) *
       Eigen::AngleAxisd(state_[4], Vector3d::UnitY()) *
       Eigen::AngleAxisd(state_[3], Vector3d::UnitX()))
          .toRotationMatrix();
  Isometry3d out = Isometry3d::Identity();
  out.linear() = R_error * T_map_camera.linear();
  out.translation() = T_map_camera.translation() + offset_.translation_m;
  return out;
}

}  // namespace asu::semantic
