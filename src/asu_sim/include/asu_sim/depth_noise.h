// Depth noise models: none, constant Gaussian (the paper: mu = 0, sigma = 0.03 m), a
// depth-dependent Kinect v1 model (sigma = k * z^2, Khoshelham & Elberink 2012), or the full
// Kinect v1 sensor "kinect_v1": the same axial noise plus disparity quantisation and missing
// returns (kinect_artifacts.h). Seeded.
//
// DepthNoise itself adds only the axial noise, for kinect_v1 too; the artefacts need the whole
// frame (colour, neighbours) and the noise-free depth, so whoever renders applies them through
// KinectSensor (kinect_sensor.h), as the Simulator and the dataset export do.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/kinect_artifacts.h"

namespace asu::sim {

enum class DepthNoiseModel { kNone, kGaussian, kKinect, kKinectV1 };

// "none", "gaussian", "kinect", "kinect_v1".
const char* DepthNoiseModelName(DepthNoiseModel model);
bool DepthNoiseModelFromName(const std::string& name, DepthNoiseModel* model);

struct DepthNoiseConfig {
  DepthNoiseModel model = DepthNoiseModel::kGaussian;
  double sigma_m = 0.03;                // kGaussian: standard deviation
  double kinect_sigma_per_m2 = 0.0028;  // kKinect, kKinectV1: sigma = k * z^2 (2.9 cm at 3.2 m)
  KinectArtifactsConfig kinect_v1;      // kKinectV1: quantisation and dropouts
  std::uint64_t seed = 1;
  Status validate() const;
};

// Adds noise in place to every finite depth; NaNs stay NaN.
//
// Speed matters (a 640x480 frame per simulated camera frame), so samples are not drawn with
// std::normal_distribution: a splitmix64 stream gives four 16-bit indices per 64-bit draw into a
// fixed table of 2^16 standard normal quantiles (Phi^-1((i + 0.5) / 2^16), rescaled to unit
// variance). Every pixel consumes one index whether its depth is valid or not (a call of n
// pixels consumes ceil(n / 4) draws), so the stream position depends only on the lengths of the
// calls, and the same seed and the same sequence of calls give identical images.
class DepthNoise {
 public:
  explicit DepthNoise(const DepthNoiseConfig& config);
  void apply(std::vector<float>* depth_m);
  void apply(float* depth_m, std::size_t count);
  void reseed(std::uint64_t seed);

  const DepthNoiseConfig& config() const { return config_; }

 private:
  DepthNoiseConfig config_;
  std::uint64_t state_;
  const float* normal_table_;  // shared, immutable table of N(0, 1) quantiles
};

}  // namespace asu::sim
