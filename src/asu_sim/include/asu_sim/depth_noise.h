// Depth noise models: none, constant Gaussian (the paper: mu = 0, sigma = 0.03 m) or a
// depth-dependent Kinect v1 model (sigma = k * z^2, Khoshelham & Elberink 2012). Seeded.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"

namespace asu::sim {

enum class DepthNoiseModel { kNone, kGaussian, kKinect };

const char* DepthNoiseModelName(DepthNoiseModel model);
bool DepthNoiseModelFromName(const std::string& name, DepthNoiseModel* model);

struct DepthNoiseConfig {
  DepthNoiseModel model = DepthNoiseModel::kGaussian;
  double sigma_m = 0.03;                    // kGaussian: standard deviation
  double kinect_sigma_per_m2 = 0.0028;      // kKinect: sigma = k * z^2 (0.0028 -> 2.8 cm at 3.2 m)
  std::uint64_t seed = 1;
  Status validate() const;
};

// Adds noise in place to every finite depth; NaNs stay NaN.
class DepthNoise {
 public:
  explicit DepthNoise(const DepthNoiseConfig& config);
  void apply(std::vector<float>* depth_m);
  void reseed(std::uint64_t seed);

 private:
  DepthNoiseConfig config_;
  std::uint64_t state_;
  std::vector<float> normal_table_;  // precomputed N(0, 1) samples
};

}  // namespace asu::sim
