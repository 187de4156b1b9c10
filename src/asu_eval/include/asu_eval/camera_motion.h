// A hand-held camera's motion over a survey trajectory: the survey robot's level, pan-rotating
// camera at a fixed height sees whole walls up to the ceiling, while a person with an RGB-D
// camera looks down at the room (20-40 deg is common), from varying heights, with a little roll,
// and often never sees the top of a wall. The dataset tool can turn the survey's camera into
// such a camera (--camera-motion handheld), so the network also learns rooms seen that way.
//
// Each frame's optical pose becomes: the survey's, raised by a height offset along the map's z,
// then turned about its own x axis by the pitch (down positive) and about its own z axis by the
// roll. Pitch, roll and height offset are independent first-order autoregressive processes
// around their means (e_k = a e_(k-1) + sqrt(1 - a^2) sigma n_k, a = exp(-1 / tau), e_0 = sigma
// n_0), clamped to their ranges. Seeded: the same seed gives the same motion.
#pragma once

#include <cstdint>
#include <string>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_eval/pose_error.h"

namespace asu::semantic {

struct CameraMotionConfig {
  bool handheld = false;  // false: the survey's camera as it is
  double pitch_mean_deg = 20.0, pitch_sigma_deg = 12.0;  // down positive
  double pitch_min_deg = -10.0, pitch_max_deg = 45.0;
  double roll_sigma_deg = 3.0, roll_max_deg = 8.0;
  double height_mean_m = 0.0, height_sigma_m = 0.25;  // added to the survey camera's height
  double height_min_m = -0.5, height_max_m = 0.45;
  double correlation_frames = 60.0;  // tau
  Status validate() const;           // names the offending field
};

// "survey" or "handheld".
std::string CameraMotionName(const CameraMotionConfig& config);

class CameraMotion {
 public:
  // config must pass validate().
  CameraMotion(const CameraMotionConfig& config, std::uint64_t seed);
  // Advances the motion by one frame and returns the camera's optical pose for the survey pose
  // T_map_optical (T_map_optical itself when not handheld).
  Isometry3d next(const Isometry3d& T_map_optical);
  double pitchDeg() const { return pitch_deg_; }
  double rollDeg() const { return roll_deg_; }
  double heightOffsetM() const { return height_m_; }

 private:
  CameraMotionConfig config_;
  SeededNormal normal_;
  bool started_ = false;
  double pitch_e_ = 0.0, roll_e_ = 0.0, height_e_ = 0.0;  // deviations from the means
  double pitch_deg_ = 0.0, roll_deg_ = 0.0, height_m_ = 0.0;
};

}  // namespace asu::semantic
