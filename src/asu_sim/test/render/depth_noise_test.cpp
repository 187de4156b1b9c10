#include "asu_sim/depth_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace asu::sim {
namespace {

constexpr std::size_t kPixels = 640 * 480;

struct Moments {
  double mean = 0.0;
  double sigma = 0.0;
  double within_one_sigma = 0.0;  // fraction of samples with |x - mean| < sigma
};

// Statistics of noisy minus clean depth over the finite pixels.
Moments NoiseMoments(const std::vector<float>& clean, const std::vector<float>& noisy) {
  double sum = 0.0, sum_sq = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    if (!std::isfinite(clean[i])) continue;
    const double e = static_cast<double>(noisy[i]) - clean[i];
    sum += e;
    sum_sq += e * e;
    ++n;
  }
  Moments m;
  m.mean = sum / n;
  m.sigma = std::sqrt(sum_sq / n - m.mean * m.mean);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    if (std::isfinite(clean[i])) inside += std::abs(noisy[i] - clean[i] - m.mean) < m.sigma;
  }
  m.within_one_sigma = static_cast<double>(inside) / n;
  return m;
}

DepthNoiseConfig Config(DepthNoiseModel model, std::uint64_t seed = 1) {
  DepthNoiseConfig config;
  config.model = model;
  config.seed = seed;
  return config;
}

TEST(DepthNoiseTest, GaussianHasZeroMeanAndTheConfiguredSigma) {
  const std::vector<float> clean(kPixels, 2.0f);  // a flat wall 2 m away
  std::vector<float> noisy = clean;
  DepthNoise noise(Config(DepthNoiseModel::kGaussian));
  noise.apply(&noisy);
  const Moments m = NoiseMoments(clean, noisy);
  EXPECT_LT(std::abs(m.mean), 0.1 * 0.03);
  EXPECT_NEAR(m.sigma, 0.03, 0.1 * 0.03);
  EXPECT_NEAR(m.sigma, 0.03, 0.01 * 0.03);
  // The shape is normal, not just the moments: 68.27 % within one sigma.
  EXPECT_NEAR(m.within_one_sigma, 0.6827, 0.005);
}

TEST(DepthNoiseTest, GaussianSigmaFollowsTheConfig) {
  const std::vector<float> clean(kPixels, 3.0f);
  std::vector<float> noisy = clean;
  DepthNoiseConfig config = Config(DepthNoiseModel::kGaussian);
  config.sigma_m = 0.01;
  DepthNoise(config).apply(&noisy);
  EXPECT_NEAR(NoiseMoments(clean, noisy).sigma, 0.01, 0.0003);
}

TEST(DepthNoiseTest, KinectSigmaGrowsWithTheSquareOfDepth) {
  const DepthNoiseConfig config = Config(DepthNoiseModel::kKinect);
  DepthNoise noise(config);
  for (float z : {1.0f, 2.0f, 4.0f}) {
    const std::vector<float> clean(kPixels, z);
    std::vector<float> noisy = clean;
    noise.apply(&noisy);
    const Moments m = NoiseMoments(clean, noisy);
    const double expected = config.kinect_sigma_per_m2 * z * z;
    EXPECT_NEAR(m.sigma, expected, 0.02 * expected) << "z " << z;
    EXPECT_LT(std::abs(m.mean), 0.05 * expected) << "z " << z;
  }
  // Within one image too: pixels at 4 m are 16 times noisier than pixels at 1 m.
  std::vector<float> clean(kPixels);
  for (std::size_t i = 0; i < kPixels; ++i) clean[i] = (i % 2) ? 4.0f : 1.0f;
  std::vector<float> noisy = clean;
  noise.apply(&noisy);
  std::vector<float> near_clean, near_noisy, far_clean, far_noisy;
  for (std::size_t i = 0; i < kPixels; ++i) {
    ((i % 2) ? far_clean : near_clean).push_back(clean[i]);
    ((i % 2) ? far_noisy : near_noisy).push_back(noisy[i]);
  }
  const double ratio =
      NoiseMoments(far_clean, far_noisy).sigma / NoiseMoments(near_clean, near_noisy).sigma;
  EXPECT_NEAR(ratio, 16.0, 0.5);
}

TEST(DepthNoiseTest, NanStaysNanAndNoneChangesNothing) {
  std::vector<float> depth(1001, 1.5f);
  for (std::size_t i = 0; i < depth.size(); i += 3)
    depth[i] = std::numeric_limits<float>::quiet_NaN();
  for (DepthNoiseModel model : {DepthNoiseModel::kGaussian, DepthNoiseModel::kKinect}) {
    std::vector<float> noisy = depth;
    DepthNoise(Config(model)).apply(&noisy);
    int changed = 0;
    for (std::size_t i = 0; i < depth.size(); ++i) {
      if (i % 3 == 0) {
        EXPECT_TRUE(std::isnan(noisy[i])) << i;
      } else {
        EXPECT_TRUE(std::isfinite(noisy[i])) << i;
        changed += noisy[i] != depth[i];
      }
    }
    EXPECT_GT(changed, 600);
  }
  std::vector<float> untouched = depth;
  DepthNoise(Config(DepthNoiseModel::kNone)).apply(&untouched);
  EXPECT_EQ(std::memcmp(untouched.data(), depth.data(), depth.size() * sizeof(float)), 0);
}

TEST(DepthNoiseTest, SameSeedSameNoiseOtherSeedOtherNoise) {
  const std::vector<float> clean(kPixels, 2.0f);
  auto run = [&](std::uint64_t seed, int frames) {
    DepthNoise noise(Config(DepthNoiseModel::kGaussian, seed));
    std::vector<float> out;
    for (int f = 0; f < frames; ++f) {
      std::vector<float> d = clean;
      noise.apply(&d);
      out.insert(out.end(), d.begin(), d.end());
    }
    return out;
  };
  const std::vector<float> a = run(7, 2);
  const std::vector<float> b = run(7, 2);
  const std::vector<float> c = run(8, 2);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == c[i];
  EXPECT_LT(same, a.size() / 100);
  // Consecutive frames of one stream differ, and reseeding restarts the stream.
  std::size_t same_frames = 0;
  for (std::size_t i = 0; i < kPixels; ++i) same_frames += a[i] == a[kPixels + i];
  EXPECT_LT(same_frames, kPixels / 100);
  DepthNoise noise(Config(DepthNoiseModel::kGaussian, 99));
  std::vector<float> d = clean;
  noise.apply(&d);
  noise.reseed(7);
  d = clean;
  noise.apply(&d);
  EXPECT_EQ(std::memcmp(d.data(), a.data(), kPixels * sizeof(float)), 0);
}

TEST(DepthNoiseTest, TailPixelsAreNoisyAndSplitsAtFourPixelsKeepTheStream) {
  // One 64-bit draw serves four pixels, so a frame split at a multiple of four gets the same
  // noise as in one call, and a length that is not a multiple of four still noises every pixel.
  std::vector<float> whole(37, 2.0f);
  DepthNoise(Config(DepthNoiseModel::kGaussian, 5)).apply(&whole);
  std::vector<float> parts(37, 2.0f);
  DepthNoise split(Config(DepthNoiseModel::kGaussian, 5));
  split.apply(parts.data(), 36);
  split.apply(parts.data() + 36, 1);
  EXPECT_EQ(std::memcmp(whole.data(), parts.data(), 37 * sizeof(float)), 0);
  for (float d : whole) EXPECT_NE(d, 2.0f);
}

TEST(DepthNoiseTest, NamesRoundTrip) {
  for (DepthNoiseModel model : {DepthNoiseModel::kNone, DepthNoiseModel::kGaussian,
                                DepthNoiseModel::kKinect, DepthNoiseModel::kKinectV1}) {
    DepthNoiseModel parsed = DepthNoiseModel::kNone;
    ASSERT_TRUE(DepthNoiseModelFromName(DepthNoiseModelName(model), &parsed));
    EXPECT_EQ(parsed, model);
  }
  EXPECT_STREQ(DepthNoiseModelName(DepthNoiseModel::kGaussian), "gaussian");
  EXPECT_STREQ(DepthNoiseModelName(DepthNoiseModel::kKinect), "kinect");
  EXPECT_STREQ(DepthNoiseModelName(DepthNoiseModel::kNone), "none");
  EXPECT_STREQ(DepthNoiseModelName(DepthNoiseModel::kKinectV1), "kinect_v1");
  DepthNoiseModel parsed = DepthNoiseModel::kKinect;
  EXPECT_FALSE(DepthNoiseModelFromName("gauss", &parsed));
  EXPECT_EQ(parsed, DepthNoiseModel::kKinect);
}

// kinect_v1's axial part is the kinect model itself (its artefacts come from KinectArtifacts).
TEST(DepthNoiseTest, KinectV1AddsTheKinectAxialNoise) {
  std::vector<float> a(1001), b(1001);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = b[i] = 0.5f + 0.004f * i;
  DepthNoise kinect(Config(DepthNoiseModel::kKinect, 3));
  DepthNoise kinect_v1(Config(DepthNoiseModel::kKinectV1, 3));
  kinect.apply(&a);
  kinect_v1.apply(&b);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  EXPECT_NE(a[500], 0.5f + 0.004f * 500);
}

TEST(DepthNoiseTest, ValidateRejectsBadValues) {
  EXPECT_TRUE(DepthNoiseConfig().validate().ok());
  DepthNoiseConfig c;
  c.sigma_m = -0.001;
  EXPECT_NE(c.validate().message().find("sigma_m"), std::string::npos);
  c.sigma_m = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(c.validate().ok());
  c = DepthNoiseConfig();
  c.kinect_sigma_per_m2 = -1.0;
  EXPECT_NE(c.validate().message().find("kinect_sigma_per_m2"), std::string::npos);
  c = DepthNoiseConfig();
  c.model = static_cast<DepthNoiseModel>(17);
  EXPECT_NE(c.validate().message().find("model"), std::string::npos);
}

}  // namespace
}  // namespace asu::sim
