// The localisation error of a survey: the pose handed to fusion is the true camera pose plus a
// slowly drifting, bounded offset, as a real robot's localisation gives (the frames themselves
// are rendered at the true pose). Each of the six components (x, y, z in the map frame; roll,
// pitch, yaw about the map axes, applied about the camera centre) is an independent first-order
// autoregressive process: e_k = a e_(k-1) + sqrt(1 - a^2) sigma n_k with a = exp(-1 / tau), so
// its stationary deviation is sigma and it decorrelates over tau frames; e_0 = sigma n_0. Each
// is clamped to +-bound_sigmas * sigma. Seeded: the same seed gives the same offsets.
#pragma once

#include <array>
#include <cstdint>

#include "asu_core/status.h"
#include "asu_core/transform.h"

namespace asu::semantic {

// Standard normal numbers from a seed (splitmix64, Box-Muller on two 53-bit uniforms, the
// pair's second value kept for the next call): fully specified, unlike the std:: distributions.
class SeededNormal {
 public:
  explicit SeededNormal(std::uint64_t seed);
  double next();

 private:
  std::uint64_t rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

struct PoseErrorConfig {
  double translation_sigma_m = 0.02;  // x and y (map frame)
  double vertical_sigma_m = 0.005;    // z
  double yaw_sigma_deg = 0.5;
  double roll_pitch_sigma_deg = 0.15;
  double correlation_frames = 50.0;  // tau
  double bound_sigmas = 2.5;
  Status validate() const;  // names the offending field
  bool enabled() const;     // some sigma > 0
};

// The offset of one frame: translation (m) and roll, pitch, yaw (rad).
struct PoseOffset {
  Vector3d translation_m = Vector3d::Zero();
  Vector3d rpy_rad = Vector3d::Zero();
};

class PoseErrorModel {
 public:
  // config must pass validate().
  PoseErrorModel(const PoseErrorConfig& config, std::uint64_t seed);

  // Advances the drift by one frame and returns the pose fusion believes for a camera truly at
  // T_map_camera (T_map_camera itself when the config is disabled).
  Isometry3d next(const Isometry3d& T_map_camera);
  // The offset applied by the last next() (zero before the first).
  const PoseOffset& offset() const { return offset_; }

 private:
  PoseErrorConfig config_;
  std::array<double, 6> sigma_;  // x, y, z (m), roll, pitch, yaw (rad)
  std::array<double, 6> state_{};
  SeededNormal normal_;
  bool started_ = false;
  PoseOffset offset_;
};

}  // namespace asu::semantic
