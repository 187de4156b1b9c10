// Pooling image evidence into voxels: a plane seen from two poses lands in its voxels with the
// right counts and means (kMean, kMax); invalid, out-of-range and mixed depths; the neighbour
// fallback; bad input refused; and the late fusion's maths.
#include "asu_semantic/view_pooling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "asu_semantic/image_model.h"

namespace asu::semantic {
namespace {

constexpr double kPlaneZ = 2.01;  // the plane z = 2.01 m of the map: voxel layer 40
constexpr int kLayer = 40;

// Depth of the plane z_map = kPlaneZ seen from T_map_optical (NaN where the ray misses it).
std::vector<float> PlaneDepth(const PinholeCamera& cam, const Isometry3d& T_map_optical) {
  std::vector<float> depth(static_cast<std::size_t>(cam.width_px) * cam.height_px);
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u) {
      const Eigen::Vector3d ray = T_map_optical.linear() * cam.backProject(u, v, 1.0);
      const double s = (kPlaneZ - T_map_optical.translation().z()) / ray.z();
      depth[v * cam.width_px + u] =
          s > 0 ? static_cast<float>(s) : std::numeric_limits<float>::quiet_NaN();
    }
  return depth;
}

// Every cell the same distribution: p1 for class 1, 1 - p1 for class 2.
std::vector<float> Uniform2(float p1) {
  std::vector<float> prob(static_cast<std::size_t>(kImageCells) * kNumClasses, 0.0f);
  for (int c = 0; c < kImageCells; ++c) {
    prob[c * kNumClasses + 1] = p1;
    prob[c * kNumClasses + 2] = 1.0f - p1;
  }
  return prob;
}

// A camera 1.5 m above the origin at z = 0.51 looking up +z (optical axis = map z).
Isometry3d LookingUp(double x_m) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x_m, 0.0, 0.51);
  return T;
}

struct PlaneViews {
  PinholeCamera cam;
  Isometry3d first = LookingUp(0.0);
  Isometry3d second;
  PlaneViews() {
    // Tilted by 20 degrees about y and moved 0.3 m in x: an oblique view of the same plane.
    second = LookingUp(0.3);
    second.linear() = Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix();
  }
};

void AddTwoViews(ViewPooling* pool, const PlaneViews& pv) {
  const std::vector<float> d1 = PlaneDepth(pv.cam, pv.first);
  const std::vector<float> d2 = PlaneDepth(pv.cam, pv.second);
  ViewStats s1, s2;
  ASSERT_TRUE(
      pool->addView({640, 480, d1.data()}, pv.cam, pv.first, Uniform2(0.6f).data(), &s1).ok());
  EXPECT_EQ(s1.cells_used, static_cast<std::size_t>(kImageCells));
  EXPECT_EQ(s1.cells_invalid + s1.cells_out_of_range, 0u);
  ASSERT_TRUE(
      pool->addView({640, 480, d2.data()}, pv.cam, pv.second, Uniform2(0.0f).data(), &s2).ok());
  EXPECT_GT(s2.cells_used, 10000u);  // some of the oblique view lies beyond max_depth_m
  EXPECT_EQ(s1.cells_used + s2.cells_used + s2.cells_out_of_range, 2u * kImageCells);
  EXPECT_EQ(pool->numViews(), 2u);
}

TEST(ViewPooling, APlaneSeenTwiceLandsInItsVoxelsWithCountsAndMeans) {
  const PlaneViews pv;
  ViewPooling pool(ViewPoolingConfig{});
  AddTwoViews(&pool, pv);
  std::size_t in_layer = 0, twice = 0;
  float p[kNumClasses];
  int views = 0;
  for (int x = -80; x <= 80; ++x)
    for (int y = -60; y <= 60; ++y) {
      for (int z : {kLayer - 1, kLayer + 1})
        EXPECT_FALSE(pool.pooled(VoxelIndex(x, y, z), p, &views));
      if (!pool.pooled(VoxelIndex(x, y, kLayer), p, &views)) continue;
      ++in_layer;
      ASSERT_GE(views, 1);
      ASSERT_LE(views, 2);
      twice += views == 2;
    }
  EXPECT_EQ(in_layer, pool.numVoxels());  // every voxel with evidence is on the plane
  EXPECT_GT(twice, 500u);
  // Straight above the first camera: both views; mean of (0.6, 0.4) and (0, 1).
  ASSERT_TRUE(pool.pooled(VoxelIndex(2, 0, kLayer), p, &views));
  EXPECT_EQ(views, 2);
  EXPECT_NEAR(p[1], 0.3f, 1e-6);
  EXPECT_NEAR(p[2], 0.7f, 1e-6);
  // Left of x = 0 only the first view (its frustum reaches x = -0.91 m, the second's starts at 0).
  ASSERT_TRUE(pool.pooled(VoxelIndex(-15, 0, kLayer), p, &views));
  EXPECT_EQ(views, 1);
  EXPECT_NEAR(p[1], 0.6f, 1e-6);
  EXPECT_GT(pool.memoryBytes(), pool.numVoxels() * kNumClasses * sizeof(float));
  EXPECT_EQ(pool.numBlocks() > 0, true);
}

TEST(ViewPooling, MaxModeTakesPerClassMaximaRenormalised) {
  const PlaneViews pv;
  ViewPoolingConfig config;
  config.mode = ViewPoolingMode::kMax;
  ViewPooling pool(config);
  AddTwoViews(&pool, pv);
  float p[kNumClasses];
  int views = 0;
  ASSERT_TRUE(pool.pooled(VoxelIndex(2, 0, kLayer), p, &views));
  EXPECT_EQ(views, 2);
  EXPECT_NEAR(p[1], 0.6f / 1.6f, 1e-6);  // max(0.6, 0) and max(0.4, 1)
  EXPECT_NEAR(p[2], 1.0f / 1.6f, 1e-6);
}

TEST(ViewPooling, DeterministicForTheSameViews) {
  const PlaneViews pv;
  ViewPooling a(ViewPoolingConfig{}), b(ViewPoolingConfig{});
  AddTwoViews(&a, pv);
  AddTwoViews(&b, pv);
  ASSERT_EQ(a.numVoxels(), b.numVoxels());
  float pa[kNumClasses], pb[kNumClasses];
  int va = 0, vb = 0;
  for (int x = -30; x <= 30; ++x)
    for (int y = -25; y <= 25; ++y) {
      ASSERT_EQ(a.pooled(VoxelIndex(x, y, kLayer), pa, &va),
                b.pooled(VoxelIndex(x, y, kLayer), pb, &vb));
      if (va == 0) continue;
      ASSERT_EQ(va, vb);
      for (int k = 0; k < kNumClasses; ++k) ASSERT_EQ(pa[k], pb[k]);
    }
}

TEST(ViewPooling, InvalidAndOutOfRangeDepthIsIgnored) {
  const PinholeCamera cam;
  const Isometry3d T = LookingUp(0.0);
  const std::vector<float> prob = Uniform2(1.0f);
  ViewPooling pool(ViewPoolingConfig{});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  ViewStats st;
  std::vector<float> depth(640 * 480, nan);
  ASSERT_TRUE(pool.addView({640, 480, depth.data()}, cam, T, prob.data(), &st).ok());
  EXPECT_EQ(st.cells_invalid, static_cast<std::size_t>(kImageCells));
  EXPECT_EQ(pool.numVoxels(), 0u);
  // Three of four columns without a return (NaN, +inf, 0): 4 of 16 valid, below half.
  std::vector<float> plane = PlaneDepth(cam, T);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      if (u % 4 != 0) plane[v * 640 + u] = (u % 4 == 1) ? nan : (u % 4 == 2 ? inf : 0.0f);
  ASSERT_TRUE(pool.addView({640, 480, plane.data()}, cam, T, prob.data(), &st).ok());
  EXPECT_EQ(st.cells_invalid, static_cast<std::size_t>(kImageCells));
  EXPECT_EQ(pool.numVoxels(), 0u);
  // One NaN column of four: 12 of 16 valid, every cell used, on the plane.
  plane = PlaneDepth(cam, T);
  for (int v = 0; v < 480; ++v) plane[v * 640 + 4 * (v % 160)] = nan;
  ASSERT_TRUE(pool.addView({640, 480, plane.data()}, cam, T, prob.data(), &st).ok());
  EXPECT_EQ(st.cells_used, static_cast<std::size_t>(kImageCells));
  EXPECT_GT(pool.numVoxels(), 1000u);
  // Beyond max_depth_m (4.5 m): counted, not pooled.
  const std::size_t before = pool.numVoxels();
  std::vector<float> far(640 * 480, 6.0f);
  ASSERT_TRUE(pool.addView({640, 480, far.data()}, cam, T, prob.data(), &st).ok());
  EXPECT_EQ(st.cells_out_of_range, static_cast<std::size_t>(kImageCells));
  EXPECT_EQ(pool.numVoxels(), before);
  EXPECT_EQ(pool.numViews(), 4u);
}

TEST(ViewPooling, ACellTakesTheLowerMedianOfItsDepths) {
  const PinholeCamera cam;
  const Isometry3d T = Isometry3d::Identity();
  // Every cell: 9 pixels at 2.01 m, 7 at 3.01 m -> the median is 2.01 (never 2.51).
  std::vector<float> depth(640 * 480);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) depth[v * 640 + u] = ((u % 4) + 4 * (v % 4)) < 9 ? 2.01f : 3.01f;
  ViewPooling pool(ViewPoolingConfig{});
  ASSERT_TRUE(pool.addView({640, 480, depth.data()}, cam, T, Uniform2(1.0f).data()).ok());
  float p[kNumClasses];
  int views = 0;
  EXPECT_TRUE(pool.pooled(VoxelIndex(0, 0, 40), p, &views));
  EXPECT_FALSE(pool.pooled(VoxelIndex(0, 0, 50), p, &views));
  EXPECT_FALSE(pool.pooled(VoxelIndex(0, 0, 60), p, &views));
}

TEST(ViewPooling, FallsBackOnTheNearestNeighbourRing) {
  const PinholeCamera cam;
  const Isometry3d T = LookingUp(0.0);
  const std::vector<float> depth = PlaneDepth(cam, T);
  ViewPooling pool(ViewPoolingConfig{});
  ASSERT_TRUE(pool.addView({640, 480, depth.data()}, cam, T, Uniform2(0.25f).data()).ok());
  float p[kNumClasses];
  int views = 0, ring = -1;
  ASSERT_TRUE(pool.pooledNear(VoxelIndex(3, 4, kLayer), p, &views, &ring));
  EXPECT_EQ(ring, 0);
  EXPECT_EQ(views, 1);
  // Above the plane: its face neighbour below, and the 4 edge neighbours are not asked for.
  ASSERT_TRUE(pool.pooledNear(VoxelIndex(3, 4, kLayer + 1), p, &views, &ring));
  EXPECT_EQ(ring, 1);
  EXPECT_EQ(views, 1);
  EXPECT_NEAR(p[1], 0.25f, 1e-6);
  EXPECT_FALSE(pool.pooled(VoxelIndex(3, 4, kLayer + 1), p, &views));
  EXPECT_FALSE(pool.pooledNear(VoxelIndex(3, 4, kLayer + 2), p, &views, &ring));
  EXPECT_EQ(views, 0);
}

TEST(ViewPooling, RefusesBadViews) {
  const PinholeCamera cam;
  ViewPooling pool(ViewPoolingConfig{});
  const std::vector<float> prob = Uniform2(1.0f);
  std::vector<float> depth(640 * 480, 2.0f);
  Status s = pool.addView({320, 240, depth.data()}, cam, Isometry3d::Identity(), prob.data());
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("320x240"), std::string::npos) << s.message();
  PinholeCamera odd = cam;
  odd.width_px = 100;
  odd.height_px = 75;
  odd.cx_px = 49.5;
  odd.cy_px = 37;
  s = pool.addView({100, 75, depth.data()}, odd, Isometry3d::Identity(), prob.data());
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("160x120"), std::string::npos) << s.message();
  Isometry3d bad = Isometry3d::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(pool.addView({640, 480, depth.data()}, cam, bad, prob.data()).ok());
  EXPECT_EQ(pool.numViews(), 0u);
  // A 320 x 240 camera has 2 x 2 cells.
  PinholeCamera half = cam;
  half.width_px = 320;
  half.height_px = 240;
  half.fx_px = half.fy_px = 262.5;
  half.cx_px = 159.5;
  half.cy_px = 119.5;
  ViewStats st;
  ASSERT_TRUE(pool.addView({320, 240, depth.data()}, half, LookingUp(0), prob.data(), &st).ok());
  EXPECT_EQ(st.cells_used, static_cast<std::size_t>(kImageCells));
  ViewPoolingConfig c;
  c.min_valid_fraction = 0.0;
  EXPECT_NE(c.validate().message().find("min_valid_fraction"), std::string::npos);
  c = ViewPoolingConfig();
  c.max_depth_m = 0.1;
  EXPECT_FALSE(c.validate().ok());
}

TEST(CombineViewEvidence, WeightZeroAndNoEvidenceAreTheThreeDMapBitForBit) {
  float p3d[kNumClasses], pooled[kNumClasses], out[kNumClasses];
  for (int k = 0; k < kNumClasses; ++k) {
    p3d[k] = (k + 1.0f) / (kNumClasses * (kNumClasses + 1) / 2.0f);
    pooled[k] = k == 3 ? 1.0f : 0.0f;
  }
  CombineViewEvidence(p3d, pooled, 5, 0.0, out);
  for (int k = 0; k < kNumClasses; ++k) EXPECT_EQ(out[k], p3d[k]);
  CombineViewEvidence(p3d, pooled, 0, 2.0, out);
  for (int k = 0; k < kNumClasses; ++k) EXPECT_EQ(out[k], p3d[k]);
}

TEST(CombineViewEvidence, UniformEvidenceChangesNothingAndResultsAreDistributions) {
  float p3d[kNumClasses] = {0}, pooled[kNumClasses], out[kNumClasses];
  p3d[1] = 0.7f;
  p3d[4] = 0.2f;
  p3d[9] = 0.1f;  // others exactly 0: stay 0
  for (int k = 0; k < kNumClasses; ++k) pooled[k] = 1.0f / kNumClasses;
  for (double w : {0.25, 1.0, 3.0}) {
    CombineViewEvidence(p3d, pooled, 3, w, out);
    for (int k = 0; k < kNumClasses; ++k) EXPECT_NEAR(out[k], p3d[k], 1e-6) << w << " " << k;
  }
  // Evidence for class 4: out_k ~ p3d_k (pooled_k + eps)^w, summing to 1.
  pooled[4] = 0.9f;
  pooled[1] = 0.1f - 15.0f * 0.0f;
  for (int k = 0; k < kNumClasses; ++k)
    if (k != 1 && k != 4) pooled[k] = 0.0f;
  for (double w : {0.5, 1.0, 2.0}) {
    CombineViewEvidence(p3d, pooled, 3, w, out);
    double sum = 0.0;
    for (int k = 0; k < kNumClasses; ++k) sum += out[k];
    EXPECT_NEAR(sum, 1.0, 1e-6);
    const double e = kViewEvidenceEps;
    EXPECT_NEAR(out[4] / out[1], (0.2 / 0.7) * std::pow((0.9 + e) / (0.1 + e), w), 1e-4);
    EXPECT_NEAR(out[9] / out[1], (0.1 / 0.7) * std::pow(e / (0.1 + e), w), 1e-6);
    EXPECT_EQ(out[0], 0.0f);
  }
  // Weight 2: the image moves the argmax from 1 to 4.
  CombineViewEvidence(p3d, pooled, 3, 2.0, out);
  EXPECT_GT(out[4], out[1]);
}

}  // namespace
}  // namespace asu::semantic
