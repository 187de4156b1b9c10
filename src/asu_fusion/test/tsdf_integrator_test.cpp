// Integration on analytic scenes: zero crossings where the surfaces are, weights, truncation,
// bad depths, the memory bound, and two voxel sizes.
#include "asu_fusion/tsdf_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "synthetic_scene.h"

namespace asu::fusion {
namespace {

using testing::Box;
using testing::LookAt;
using testing::Plane;
using testing::RenderDepth;
using testing::SmallCamera;

DepthImageView View(const PinholeCamera& cam, const std::vector<float>& depth) {
  return DepthImageView{cam.width_px, cam.height_px, depth.data()};
}

void Integrate(const PinholeCamera& cam, const std::vector<float>& depth, const Isometry3d& T,
               TsdfVolume* volume, IntegrationResult* result) {
  TsdfIntegrator integrator;
  ASSERT_TRUE(integrator.integrate(View(cam, depth), nullptr, cam, T, volume, result).ok());
}

// Zero crossings of the TSDF along the grid line through voxel `start` in direction `axis`
// (observed voxels only), as map-frame coordinates along that axis.
std::vector<double> ZeroCrossings(const TsdfVolume& volume, VoxelIndex start, int axis, int count) {
  std::vector<double> crossings;
  const double s = volume.config().voxel_size_m;
  Voxel a, b;
  for (int i = 0; i + 1 < count; ++i) {
    VoxelIndex ia = start, ib = start;
    ia[axis] += i;
    ib[axis] += i + 1;
    if (!volume.voxel(ia, &a) || !volume.voxel(ib, &b) || a.weight <= 0 || b.weight <= 0) continue;
    if ((a.tsdf_m >= 0) == (b.tsdf_m >= 0)) continue;
    const double t = a.tsdf_m / (a.tsdf_m - b.tsdf_m);
    crossings.push_back((ia[axis] + 0.5 + t) * s);
  }
  return crossings;
}

TEST(TsdfIntegrator, FrontalPlaneZeroCrossingWithinHalfVoxel) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig{});
  const Plane wall{Eigen::Vector3d::UnitX(), 2.03};
  const Isometry3d T = LookAt({0.0, 0.1, 1.0}, {3.0, 0.1, 1.0});
  IntegrationResult r;
  Integrate(cam, RenderDepth(cam, T, wall), T, &volume, &r);
  EXPECT_EQ(r.pixels_used, static_cast<std::size_t>(cam.width_px * cam.height_px));
  int lines = 0;
  for (int j = -10; j <= 10; ++j) {
    for (int k = 10; k <= 30; ++k) {
      const std::vector<double> c = ZeroCrossings(volume, VoxelIndex(30, j, k), 0, 20);
      ASSERT_EQ(c.size(), 1u) << "line y " << j << " z " << k;
      EXPECT_NEAR(c[0], 2.03, 0.025);
      ++lines;
    }
  }
  EXPECT_EQ(lines, 21 * 21);
}

TEST(TsdfIntegrator, ObliqueFloorAndBoxZeroCrossingsWithinHalfVoxel) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig{});
  const Plane floor{Eigen::Vector3d::UnitZ(), 0.013};
  const Box box{{2.0, -0.31, 0.013}, {2.6, 0.37, 0.77}};
  IntegrationResult r;
  for (int f = 0; f < 5; ++f) {
    const Isometry3d T = LookAt({0.4 + 0.05 * f, -1.0 - 0.05 * f, 1.2}, {2.3, 0.03, 0.4});
    Integrate(cam, RenderDepth(cam, T, floor, box), T, &volume, &r);
  }
  const double s = volume.config().voxel_size_m;
  int checked = 0;
  // Lines across each visible face, kept a truncation distance away from the face's edges
  // (where the projective distance mixes two faces).
  auto check_face = [&](int axis, double face_m, const Eigen::Vector3d& lo,
                        const Eigen::Vector3d& hi) {
    for (double a = lo[(axis + 1) % 3]; a <= hi[(axis + 1) % 3]; a += s) {
      for (double b = lo[(axis + 2) % 3]; b <= hi[(axis + 2) % 3]; b += s) {
        Eigen::Vector3d p;
        p[axis] = face_m - 5 * s;
        p[(axis + 1) % 3] = a;
        p[(axis + 2) % 3] = b;
        const VoxelIndex start = VoxelIndexOf(p, s);
        const std::vector<double> c = ZeroCrossings(volume, start, axis, 10);
        ASSERT_FALSE(c.empty()) << "axis " << axis << " at " << p.transpose();
        for (double x : c)
          EXPECT_NEAR(x, face_m, 0.5 * s) << "axis " << axis << " at " << p.transpose();
        ++checked;
      }
    }
  };
  check_face(0, 2.0, {0, -0.1, 0.25}, {0, 0.17, 0.55});  // front face x = 2.0
  check_face(1, -0.31, {2.2, 0, 0.25}, {2.4, 0, 0.55});  // side face y = -0.31
  check_face(2, 0.013, {1.5, -0.5, 0}, {1.8, 0.0, 0});   // floor in front of the box
  EXPECT_GT(checked, 50);
}

TEST(TsdfIntegrator, WeightsAccumulateAndSaturateAtMaxWeight) {
  const PinholeCamera cam = SmallCamera();
  TsdfConfig config;
  config.max_weight = 7.0;
  TsdfVolume volume(config);
  const Plane wall{Eigen::Vector3d::UnitX(), 2.03};
  const Isometry3d T = LookAt({0.0, 0.1, 1.0}, {3.0, 0.1, 1.0});
  const std::vector<float> depth = RenderDepth(cam, T, wall);
  const VoxelIndex near_surface = VoxelIndexOf({2.0, 0.1, 1.0}, config.voxel_size_m);
  Voxel v;
  IntegrationResult r;
  for (int n = 1; n <= 10; ++n) {
    Integrate(cam, depth, T, &volume, &r);
    ASSERT_TRUE(volume.voxel(near_surface, &v));
    EXPECT_FLOAT_EQ(v.weight, std::min(n, 7)) << "after " << n << " frames";
  }
  // The same observation every time: the average stays the one distance.
  EXPECT_NEAR(v.tsdf_m, 2.03 - 2.025, 1e-3);
}

TEST(TsdfIntegrator, VoxelsBeyondTruncationBehindTheSurfaceStayUntouched) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig{});
  const double trunc = volume.config().truncation_distance_m;
  const Plane wall{Eigen::Vector3d::UnitX(), 2.03};
  const Isometry3d T = LookAt({0.0, 0.1, 1.0}, {3.0, 0.1, 1.0});
  IntegrationResult r;
  Integrate(cam, RenderDepth(cam, T, wall), T, &volume, &r);
  int behind = 0, in_band = 0;
  for (const auto& entry : volume.blocks()) {
    const TsdfBlock& b = *entry.second;
    const int s = b.block_size_voxels;
    for (int i = 0; i < s * s * s; ++i) {
      const VoxelIndex vi = b.index * s + VoxelIndex(i % s, (i / s) % s, i / (s * s));
      const double x = VoxelCenter(vi, volume.config().voxel_size_m).x();
      if (x > 2.03 + trunc + 1e-3) {
        ++behind;
        EXPECT_EQ(b.weight[i], 0.0f) << "voxel at x " << x;
      } else if (x > 2.03 - trunc && b.weight[i] > 0) {
        ++in_band;
        EXPECT_GE(b.tsdf_m[i], -trunc - 1e-5);
        EXPECT_LE(b.tsdf_m[i], trunc + 1e-5);
      }
    }
  }
  EXPECT_GT(behind, 1000);  // the blocks reach behind the band, so the check had voxels to test
  EXPECT_GT(in_band, 1000);
}

TEST(TsdfIntegrator, BadDepthsAreSkippedAndCounted) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig{});
  const Plane wall{Eigen::Vector3d::UnitX(), 2.03};
  const Isometry3d T = LookAt({0.0, 0.1, 1.0}, {3.0, 0.1, 1.0});
  std::vector<float> depth = RenderDepth(cam, T, wall);
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(), 0.0f, -1.5f};
  // The left half gets bad values (cycled), two pixels are out of the range [0.5, 4.5].
  std::size_t invalid = 0;
  for (int v = 0; v < cam.height_px; ++v) {
    for (int u = 0; u < cam.width_px / 2; ++u, ++invalid)
      depth[v * cam.width_px + u] = bad[(u + v) % 5];
  }
  depth[cam.width_px - 1] = 0.2f;
  depth[2 * cam.width_px - 1] = 9.0f;
  IntegrationResult r;
  Integrate(cam, depth, T, &volume, &r);
  EXPECT_EQ(r.pixels_invalid, invalid);
  EXPECT_EQ(r.pixels_out_of_range, 2u);
  EXPECT_EQ(r.pixels_used, cam.width_px * cam.height_px - invalid - 2);
  // No voxel whose centre projects onto the bad half was touched.
  const Isometry3d T_optical_map = T.inverse();
  int right_half = 0;
  for (const auto& entry : volume.blocks()) {
    const TsdfBlock& b = *entry.second;
    const int s = b.block_size_voxels;
    for (int i = 0; i < s * s * s; ++i) {
      if (b.weight[i] == 0.0f) continue;
      const VoxelIndex vi = b.index * s + VoxelIndex(i % s, (i / s) % s, i / (s * s));
      double u = 0, v = 0;
      ASSERT_TRUE(cam.project(T_optical_map * VoxelCenter(vi, 0.05), &u, &v));
      EXPECT_GT(u, cam.width_px / 2 - 0.5 - 1e-3);
      ++right_half;
    }
  }
  EXPECT_GT(right_half, 1000);
  // A frame without one valid pixel changes nothing.
  const std::vector<float> all_nan(depth.size(), std::numeric_limits<float>::quiet_NaN());
  TsdfVolume empty(TsdfConfig{});
  Integrate(cam, all_nan, T, &empty, &r);
  EXPECT_EQ(empty.numBlocks(), 0u);
  EXPECT_TRUE(r.changed_blocks.empty());
  EXPECT_EQ(r.pixels_invalid, depth.size());
}

TEST(TsdfIntegrator, RejectsImagesOfTheWrongSizeAndBadPoses) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig{});
  TsdfIntegrator integrator;
  IntegrationResult r;
  const std::vector<float> depth(100 * 100, 1.0f);
  EXPECT_FALSE(
      integrator
          .integrate({100, 100, depth.data()}, nullptr, cam, Isometry3d::Identity(), &volume, &r)
          .ok());
  const std::vector<float> good(cam.width_px * cam.height_px, 1.0f);
  const std::vector<std::uint8_t> rgb(3 * 10 * 10, 0);
  const ColorImageView small_rgb{10, 10, rgb.data()};
  EXPECT_FALSE(
      integrator.integrate(View(cam, good), &small_rgb, cam, Isometry3d::Identity(), &volume, &r)
          .ok());
  Isometry3d nan_pose = Isometry3d::Identity();
  nan_pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(integrator.integrate(View(cam, good), nullptr, cam, nan_pose, &volume, &r).ok());
  EXPECT_EQ(volume.numBlocks(), 0u);
}

TEST(TsdfIntegrator, FineVoxelsWork) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig::ForVoxelSize(0.02));
  EXPECT_DOUBLE_EQ(volume.config().truncation_distance_m, 0.06);
  const Plane wall{Eigen::Vector3d::UnitX(), 2.031};
  const Isometry3d T = LookAt({0.0, 0.1, 1.0}, {3.0, 0.1, 1.0});
  IntegrationResult r;
  Integrate(cam, RenderDepth(cam, T, wall), T, &volume, &r);
  int lines = 0;
  for (int j = -20; j <= 20; j += 2) {
    for (int k = 30; k <= 70; k += 2) {
      const std::vector<double> c = ZeroCrossings(volume, VoxelIndex(95, j, k), 0, 15);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0], 2.031, 0.01);
      ++lines;
    }
  }
  EXPECT_EQ(lines, 21 * 21);
  EXPECT_EQ(volume.numBlocks(), r.changed_blocks.size());
}

TEST(TsdfIntegrator, MaxBlocksIsRespected) {
  const PinholeCamera cam = SmallCamera();
  TsdfConfig config;
  config.max_blocks = 10;
  TsdfVolume volume(config);
  const Plane wall{Eigen::Vector3d::UnitX(), 2.03};
  IntegrationResult r;
  for (int f = 0; f < 3; ++f) {
    const Isometry3d T = LookAt({0.0, 0.5 * f, 1.0}, {3.0, 0.5 * f, 1.0});
    Integrate(cam, RenderDepth(cam, T, wall), T, &volume, &r);
    EXPECT_LE(volume.numBlocks(), 10u);
    EXPECT_GT(r.blocks_refused, 0u);
  }
  EXPECT_EQ(volume.numBlocks(), 10u);
}

}  // namespace
}  // namespace asu::fusion
