// The Kinect v1 artefacts on synthetic depth images: the disparity steps, the projector shadow
// and edge band at a depth step, glancing and dark dropouts, determinism and validation.
#include "asu_sim/kinect_artifacts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "asu_sim/depth_noise.h"

namespace asu::sim {
namespace {

constexpr int kW = 640;
constexpr int kH = 480;
constexpr float kInf = std::numeric_limits<float>::infinity();

// Only the rule under test: no random speckle.
KinectArtifactsConfig Quiet() {
  KinectArtifactsConfig config;
  config.speckle_dropout = 0.0;
  return config;
}

std::vector<float> Flat(float z_m) { return std::vector<float>(kW * kH, z_m); }

// Depth of the plane {X : n . X = offset_m} along each pixel's ray, with the renderer's range
// rules (nearer than 0.5 m NaN, beyond 4.5 m or behind +inf).
std::vector<float> Plane(const PinholeCamera& camera, const Eigen::Vector3d& n, double offset_m) {
  std::vector<float> depth(kW * kH);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d ray((u - camera.cx_px) / camera.fx_px,
                                (v - camera.cy_px) / camera.fy_px, 1.0);
      const double dot = n.dot(ray);
      const double z = dot > 0.0 ? offset_m / dot : INFINITY;
      depth[v * kW + u] = z > 4.5 ? kInf : (z < 0.5 ? NAN : static_cast<float>(z));
    }
  }
  return depth;
}

double DroppedFraction(const std::vector<float>& depth, int u0, int u1, int v0, int v1) {
  int dropped = 0, total = 0;
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u, ++total) dropped += std::isnan(depth[v * kW + u]);
  }
  return static_cast<double>(dropped) / total;
}

TEST(KinectArtifactsTest, DepthsSnapToDisparityStepsGrowingWithZSquared) {
  const KinectArtifactsConfig config;
  // f * b / step = 580 * 0.075 / 0.125 = 348: the representable depths are 348 / k.
  EXPECT_FLOAT_EQ(QuantizeKinectDepth(config, 1.0f), 1.0f);
  EXPECT_FLOAT_EQ(QuantizeKinectDepth(config, 1.001f), 1.0f);
  EXPECT_FLOAT_EQ(QuantizeKinectDepth(config, 4.0f), 348.0f / 87.0f);
  auto steps_near = [&](float z_m) {
    std::set<float> values;
    for (float z = 0.97f * z_m; z < 1.03f * z_m; z += 0.0002f * z_m) {
      const float q = QuantizeKinectDepth(config, z);
      const double k = 348.0 / q;
      EXPECT_NEAR(k, std::round(k), 1e-3) << z;            // representable
      EXPECT_FLOAT_EQ(QuantizeKinectDepth(config, q), q);  // idempotent
      values.insert(q);
    }
    std::vector<float> sorted(values.begin(), values.end());
    // The step closest to z_m.
    double best = 0.0, best_distance = INFINITY;
    for (std::size_t i = 1; i < sorted.size(); ++i) {
      const double mid = 0.5 * (sorted[i] + sorted[i - 1]);
      if (std::abs(mid - z_m) < best_distance) {
        best_distance = std::abs(mid - z_m);
        best = sorted[i] - sorted[i - 1];
      }
    }
    return best;
  };
  EXPECT_NEAR(steps_near(1.0f), 0.0029, 0.0002);  // z^2 * step / (f * b)
  EXPECT_NEAR(steps_near(4.0f), 0.046, 0.002);
  KinectArtifactsConfig off = config;
  off.disparity_step_px = 0.0;
  EXPECT_EQ(QuantizeKinectDepth(off, 1.2345f), 1.2345f);
}

TEST(KinectArtifactsTest, QuantisesAfterTheNoise) {
  const PinholeCamera camera;
  std::vector<float> depth = Flat(2.0f);
  DepthNoiseConfig noise_config;
  noise_config.model = DepthNoiseModel::kKinectV1;
  DepthNoise noise(noise_config);
  KinectArtifacts artifacts(Quiet(), 3);
  artifacts.apply(camera, depth.data(), nullptr, &noise);
  std::set<float> values;
  for (float z : depth) {
    if (std::isnan(z)) continue;
    const double k = 348.0 / z;
    ASSERT_NEAR(k, std::round(k), 1e-3) << z;
    values.insert(z);
  }
  // sigma = 0.0028 * 4 = 1.1 cm over steps of 1.15 cm: several levels, around 2 m.
  EXPECT_GE(values.size(), 5u);
  EXPECT_NEAR(*values.begin() + *values.rbegin(), 4.0, 0.1);
  EXPECT_EQ(artifacts.lastStats().dropped(), 0u);  // a frontal wall: nothing to drop
  EXPECT_EQ(artifacts.lastStats().valid_in, static_cast<std::size_t>(kW * kH));
}

TEST(KinectArtifactsTest, ProjectorShadowLeftOfAForegroundEdge) {
  const PinholeCamera camera;  // fx 525
  KinectArtifactsConfig config = Quiet();
  config.edge_width_px = 0;  // the shadow alone
  // Foreground at 1 m on the right half, wall at 2 m on the left: the projector, 7.5 cm to the
  // right, cannot light 525 * 0.075 * (1/1 - 1/2) = 19.7 px of wall left of the edge.
  std::vector<float> depth = Flat(2.0f);
  for (int v = 0; v < kH; ++v) {
    for (int u = 320; u < kW; ++u) depth[v * kW + u] = 1.0f;
  }
  KinectArtifacts artifacts(config, 1);
  std::vector<float> right = depth;
  artifacts.apply(camera, right.data(), nullptr, nullptr);
  EXPECT_EQ(DroppedFraction(right, 301, 320, 0, kH), 1.0);
  EXPECT_EQ(DroppedFraction(right, 0, 299, 0, kH), 0.0);
  EXPECT_EQ(DroppedFraction(right, 320, kW, 0, kH), 0.0);  // the foreground itself is lit
  EXPECT_EQ(artifacts.lastStats().shadow, artifacts.lastStats().dropped());
  // Mirrored (foreground on the left): the shadow falls behind it, out of sight.
  std::vector<float> left(depth.size());
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) left[v * kW + u] = depth[v * kW + (kW - 1 - u)];
  }
  artifacts.apply(camera, left.data(), nullptr, nullptr);
  EXPECT_EQ(artifacts.lastStats().dropped(), 0u);
}

TEST(KinectArtifactsTest, EdgeBandDropsAroundADepthStepOnly) {
  const PinholeCamera camera;
  KinectArtifactsConfig config = Quiet();
  config.projector_shadow = false;
  config.edge_width_px = 2;
  config.edge_dropout = 0.8;
  std::vector<float> depth = Flat(2.0f);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < 320; ++u) depth[v * kW + u] = 1.0f;
  }
  KinectArtifacts artifacts(config, 9);
  artifacts.apply(camera, depth.data(), nullptr, nullptr);
  // The jump lies between u = 319 and 320; the band is u = 318..321.
  EXPECT_NEAR(DroppedFraction(depth, 318, 322, 0, kH), 0.8, 0.05);
  EXPECT_EQ(DroppedFraction(depth, 0, 318, 0, kH), 0.0);
  EXPECT_EQ(DroppedFraction(depth, 322, kW, 0, kH), 0.0);
  EXPECT_EQ(artifacts.lastStats().edge, artifacts.lastStats().dropped());
  // A small step (5 mm at 2 m: 0.05 px of disparity) is no edge.
  std::vector<float> small = Flat(2.0f);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < 320; ++u) small[v * kW + u] = 1.995f;
  }
  artifacts.apply(camera, small.data(), nullptr, nullptr);
  EXPECT_EQ(artifacts.lastStats().dropped(), 0u);
}

TEST(KinectArtifactsTest, GlancingPlaneDropsFrontalPlaneDoesNot) {
  const PinholeCamera camera;
  const KinectArtifactsConfig config = Quiet();
  KinectArtifacts artifacts(config, 5);
  std::vector<float> frontal = Plane(camera, Eigen::Vector3d(0, 0, 1), 2.0);
  artifacts.apply(camera, frontal.data(), nullptr, nullptr);
  EXPECT_EQ(artifacts.lastStats().glancing, 0u);
  // A wall seen at 80 degrees at the image centre (its normal turned 80 degrees about y).
  const double a = 80.0 * M_PI / 180.0;
  std::vector<float> glancing = Plane(camera, Eigen::Vector3d(std::sin(a), 0, std::cos(a)), 0.4);
  artifacts.apply(camera, glancing.data(), nullptr, nullptr);
  const KinectArtifactsStats& stats = artifacts.lastStats();
  EXPECT_GT(stats.glancing, 0.08 * stats.valid_in);
  // At the centre the ramp gives 0.95 * (cos 72 - cos 80) / (cos 72 - cos 86) = 0.54.
  EXPECT_NEAR(DroppedFraction(glancing, 310, 330, 140, 340), 0.54, 0.1);
  // Farther right the wall is seen more frontally: fewer dropouts.
  EXPECT_LT(DroppedFraction(glancing, 600, 640, 140, 340),
            DroppedFraction(glancing, 310, 330, 140, 340) - 0.2);
}

TEST(KinectArtifactsTest, DarkPatchDrops) {
  const PinholeCamera camera;
  const KinectArtifactsConfig config = Quiet();
  std::vector<std::uint8_t> rgb(3 * kW * kH, 200);
  for (int v = 100; v < 200; ++v) {
    for (int u = 100; u < 300; ++u) std::memset(&rgb[3 * (v * kW + u)], 10, 3);
  }
  KinectArtifacts artifacts(config, 2);
  std::vector<float> depth = Flat(2.0f);
  artifacts.apply(camera, depth.data(), rgb.data(), nullptr);
  // Luma 10: 0.8 * (30 - 10) / 30 = 0.53.
  EXPECT_NEAR(DroppedFraction(depth, 100, 300, 100, 200), 0.533, 0.03);
  EXPECT_EQ(artifacts.lastStats().dark, artifacts.lastStats().dropped());
  EXPECT_EQ(artifacts.lastStats().dropped(),
            static_cast<std::size_t>(DroppedFraction(depth, 0, kW, 0, kH) * kW * kH + 0.5));
  std::vector<float> no_rgb = Flat(2.0f);
  artifacts.apply(camera, no_rgb.data(), nullptr, nullptr);  // no colour: no dark rule
  EXPECT_EQ(artifacts.lastStats().dropped(), 0u);
}

TEST(KinectArtifactsTest, SpeckleRateAndRangeEndsKept) {
  const PinholeCamera camera;
  KinectArtifactsConfig config;
  config.speckle_dropout = 0.01;
  std::vector<float> depth = Flat(2.0f);
  for (int u = 0; u < kW; ++u) depth[u] = kInf;  // top row too far
  KinectArtifacts artifacts(config, 4);
  artifacts.apply(camera, depth.data(), nullptr, nullptr);
  for (int u = 0; u < kW; ++u) EXPECT_EQ(depth[u], kInf);
  EXPECT_NEAR(DroppedFraction(depth, 0, kW, 10, kH), 0.01, 0.002);
  EXPECT_EQ(artifacts.lastStats().speckle, artifacts.lastStats().dropped() -
                                               artifacts.lastStats().edge);
}

TEST(KinectArtifactsTest, SameSeedSameImageOtherSeedOther) {
  const PinholeCamera camera;
  const KinectArtifactsConfig config;
  const double a = 60.0 * M_PI / 180.0;
  const std::vector<float> clean =
      Plane(camera, Eigen::Vector3d(std::sin(a), 0.3, std::cos(a)).normalized(), 1.0);
  DepthNoiseConfig noise_config;
  noise_config.model = DepthNoiseModel::kKinectV1;
  auto run = [&](std::uint64_t seed, int frames) {
    KinectArtifacts artifacts(config, seed);
    DepthNoise noise(noise_config);
    std::vector<float> depth;
    for (int f = 0; f < frames; ++f) {
      depth = clean;
      artifacts.apply(camera, depth.data(), nullptr, &noise);
    }
    return depth;
  };
  const std::vector<float> a1 = run(7, 2), a2 = run(7, 2), b = run(8, 2), c = run(7, 1);
  EXPECT_EQ(std::memcmp(a1.data(), a2.data(), a1.size() * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(a1.data(), b.data(), a1.size() * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(a1.data(), c.data(), a1.size() * sizeof(float)), 0);  // stream advances
}

TEST(KinectArtifactsTest, ValidateNamesTheBadField) {
  EXPECT_TRUE(KinectArtifactsConfig().validate().ok());
  auto message = [](auto edit) {
    KinectArtifactsConfig c;
    edit(&c);
    return c.validate().message();
  };
  EXPECT_NE(message([](auto* c) { c->baseline_m = 0.0; }).find("baseline_m"), std::string::npos);
  EXPECT_NE(message([](auto* c) { c->disparity_step_px = -1.0; }).find("disparity_step_px"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->disparity_focal_px = NAN; }).find("disparity_focal_px"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->edge_width_px = -1; }).find("edge_width_px"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->glancing_end_deg = 60.0; }).find("glancing_start_deg"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->dark_max_dropout = 1.5; }).find("dark_max_dropout"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->speckle_dropout = NAN; }).find("speckle_dropout"),
            std::string::npos);
  DepthNoiseConfig noise;
  noise.model = DepthNoiseModel::kKinectV1;
  noise.kinect_v1.edge_dropout = 2.0;
  EXPECT_NE(noise.validate().message().find("kinect_v1.edge_dropout"), std::string::npos);
  noise.model = DepthNoiseModel::kGaussian;  // the artefacts are not used: not checked
  EXPECT_TRUE(noise.validate().ok());
}

// Not a benchmark: the time of one VGA frame, for the record (the budget is a few ms).
TEST(KinectArtifactsTest, RecordsTheTimeOfOneFrame) {
  const PinholeCamera camera;
  const double a = 50.0 * M_PI / 180.0;
  const std::vector<float> clean = Plane(camera, Eigen::Vector3d(std::sin(a), 0, std::cos(a)), 1.0);
  const std::vector<std::uint8_t> rgb(3 * kW * kH, 20);
  KinectArtifacts artifacts(KinectArtifactsConfig(), 1);
  DepthNoiseConfig noise_config;
  noise_config.model = DepthNoiseModel::kKinectV1;
  DepthNoise noise(noise_config);
  std::vector<float> depth = clean;
  constexpr int kFrames = 10;
  // Process CPU time: the machines running the tests are shared.
  auto cpu_ms = [] {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
  };
  const double start = cpu_ms();
  for (int f = 0; f < kFrames; ++f) {
    depth = clean;
    artifacts.apply(camera, depth.data(), rgb.data(), &noise);
  }
  const double ms = cpu_ms() - start;
  RecordProperty("ms_per_frame", std::to_string(ms / kFrames));
  std::printf("kinect artefacts: %.2f ms CPU per 640x480 frame\n", ms / kFrames);
  EXPECT_GT(artifacts.lastStats().dark, 0u);
}

}  // namespace
}  // namespace asu::sim
