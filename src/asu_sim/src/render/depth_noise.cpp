#include "asu_sim/depth_noise.h"

#include <cmath>

#include "splitmix64.h"

namespace asu::sim {

namespace {

constexpr int kTableBits = 16;
constexpr std::size_t kTableSize = std::size_t{1} << kTableBits;
constexpr std::uint64_t kTableMask = kTableSize - 1;

double StandardNormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Phi^-1(p) for p in (0, 0.5]: the rational start of Abramowitz & Stegun 26.2.23 (error < 4.5e-4)
// polished by Newton steps on the exact CDF.
double StandardNormalQuantileLowerHalf(double p) {
  const double t = std::sqrt(-2.0 * std::log(p));
  double x = -(t - (2.515517 + t * (0.802853 + t * 0.010328)) /
                       (1.0 + t * (1.432788 + t * (0.189269 + t * 0.001308))));
  for (int i = 0; i < 4; ++i) {
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
    x -= (StandardNormalCdf(x) - p) / pdf;
  }
  return x;
}

// Quantiles at the centres of 2^16 equal-probability bins: a uniform index into the table is a
// sample of N(0, 1) quantised to 2^16 levels, with an exactly symmetric (zero-mean) distribution.
// The tails beyond +-4.3 sigma are cut, so the table is rescaled to unit variance.
std::vector<float> BuildNormalTable() {
  std::vector<double> q(kTableSize);
  for (std::size_t i = 0; i < kTableSize / 2; ++i) {
    const double x = StandardNormalQuantileLowerHalf((i + 0.5) / kTableSize);
    q[i] = x;
    q[kTableSize - 1 - i] = -x;
  }
  double sum_sq = 0.0;
  for (double x : q) sum_sq += x * x;
  const double scale = 1.0 / std::sqrt(sum_sq / kTableSize);
  std::vector<float> table(kTableSize);
  for (std::size_t i = 0; i < kTableSize; ++i) table[i] = static_cast<float>(q[i] * scale);
  return table;
}

const std::vector<float>& NormalTable() {
  static const std::vector<float> table = BuildNormalTable();
  return table;
}

// Adds scale(d) * N(0, 1) to each depth d, four pixels per 64-bit draw. NaN + x stays NaN, so
// invalid pixels need no branch.
template <typename Scale>
void AddNoise(const float* table, std::uint64_t* state, float* depth_m, std::size_t count,
              Scale scale) {
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    const std::uint64_t r = SplitMix64(state);
    float* d = depth_m + i;
    d[0] += scale(d[0]) * table[r & kTableMask];
    d[1] += scale(d[1]) * table[(r >> 16) & kTableMask];
    d[2] += scale(d[2]) * table[(r >> 32) & kTableMask];
    d[3] += scale(d[3]) * table[(r >> 48) & kTableMask];
  }
  if (i < count) {
    std::uint64_t r = SplitMix64(state);
    for (; i < count; ++i, r >>= kTableBits)
      depth_m[i] += scale(depth_m[i]) * table[r & kTableMask];
  }
}

}  // namespace

const char* DepthNoiseModelName(DepthNoiseModel model) {
  switch (model) {
    case DepthNoiseModel::kNone:
      return "none";
    case DepthNoiseModel::kGaussian:
      return "gaussian";
    case DepthNoiseModel::kKinect:
      return "kinect";
    case DepthNoiseModel::kKinectV1:
      return "kinect_v1";
  }
  return "invalid";
}

bool DepthNoiseModelFromName(const std::string& name, DepthNoiseModel* model) {
  for (DepthNoiseModel m : {DepthNoiseModel::kNone, DepthNoiseModel::kGaussian,
                            DepthNoiseModel::kKinect, DepthNoiseModel::kKinectV1}) {
    if (name == DepthNoiseModelName(m)) {
      *model = m;
      return true;
    }
  }
  return false;
}

Status DepthNoiseConfig::validate() const {
  if (model != DepthNoiseModel::kNone && model != DepthNoiseModel::kGaussian &&
      model != DepthNoiseModel::kKinect && model != DepthNoiseModel::kKinectV1) {
    return Status::Error("model must be one of none, gaussian, kinect, kinect_v1");
  }
  if (!std::isfinite(sigma_m) || sigma_m < 0.0 || sigma_m > 1.0) {
    return Status::Error("sigma_m must be in [0, 1] m");
  }
  if (!std::isfinite(kinect_sigma_per_m2) || kinect_sigma_per_m2 < 0.0 ||
      kinect_sigma_per_m2 > 1.0) {
    return Status::Error("kinect_sigma_per_m2 must be in [0, 1] 1/m");
  }
  if (model == DepthNoiseModel::kKinectV1) {
    if (Status s = kinect_v1.validate(); !s.ok()) return Status::Error("kinect_v1." + s.message());
  }
  return Status::Ok();
}

DepthNoise::DepthNoise(const DepthNoiseConfig& config)
    : config_(config), state_(0), normal_table_(NormalTable().data()) {
  reseed(config.seed);
}

void DepthNoise::reseed(std::uint64_t seed) {
  config_.seed = seed;
  state_ = SplitMixStateForSeed(seed);
}

void DepthNoise::apply(std::vector<float>* depth_m) { apply(depth_m->data(), depth_m->size()); }

void DepthNoise::apply(float* depth_m, std::size_t count) {
  switch (config_.model) {
    case DepthNoiseModel::kNone:
      return;
    case DepthNoiseModel::kGaussian: {
      const float sigma_m = static_cast<float>(config_.sigma_m);
      AddNoise(normal_table_, &state_, depth_m, count, [sigma_m](float) { return sigma_m; });
      return;
    }
    case DepthNoiseModel::kKinect:
    case DepthNoiseModel::kKinectV1: {
      const float k = static_cast<float>(config_.kinect_sigma_per_m2);
      AddNoise(normal_table_, &state_, depth_m, count, [k](float z_m) { return k * z_m * z_m; });
      return;
    }
  }
}

}  // namespace asu::sim
