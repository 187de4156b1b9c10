#include "asu_occupancy/frame_ray_caster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "asu_occupancy/occupancy_map.h"
#include "asu_occupancy/octree_keys.h"
#include "synthetic_scene.h"

namespace asu::occupancy {
namespace {

using KeyCodes = std::set<std::uint64_t>;

KeyCodes CodesOf(const std::vector<octomap::OcTreeKey>& keys) {
  KeyCodes codes;
  for (const auto& k : keys) codes.insert(MortonOfKey(k));
  return codes;
}

// A 1x1 camera whose only pixel looks along the optical axis.
test::OwnedFrame OnePixel(float depth_m) {
  test::OwnedFrame f;
  f.camera.width_px = f.camera.height_px = 1;
  f.camera.fx_px = f.camera.fy_px = 500.0;
  f.camera.cx_px = f.camera.cy_px = 0.0;
  f.depth_m = {depth_m};
  return f;
}

const Eigen::Vector3d kEye(0.0123, 0.0217, 0.0311);  // inside voxel (0, 0, 0)

TEST(SingleRay, CarvesFreeCellsAndMarksTheEndOccupied) {
  OccupancyMap map{OccupancyConfig()};
  const Isometry3d T = test::LookAt(kEye, kEye + Eigen::Vector3d::UnitX());
  InsertStats stats;
  ASSERT_TRUE(map.insertFrame(OnePixel(1.0f).view(), T, &stats).ok());
  // The end x = 1.0123 m lies in voxel 20; voxels 0..19 of the row are free, nothing else known.
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(map.classOf(VoxelIndex(i, 0, 0)), VoxelClass::kFree) << i;
    EXPECT_FLOAT_EQ(map.logOdds(VoxelIndex(i, 0, 0)), -0.4054651f);
  }
  EXPECT_EQ(map.classOf(VoxelIndex(20, 0, 0)), VoxelClass::kOccupied);
  EXPECT_FLOAT_EQ(map.logOdds(VoxelIndex(20, 0, 0)), 0.8472979f);
  EXPECT_EQ(map.classOf(VoxelIndex(21, 0, 0)), VoxelClass::kUnknown);
  EXPECT_EQ(map.classOf(VoxelIndex(5, 1, 0)), VoxelClass::kUnknown);
  EXPECT_EQ(map.classOf(VoxelIndex(-1, 0, 0)), VoxelClass::kUnknown);
  EXPECT_EQ(map.numFree(), 20u);
  EXPECT_EQ(map.numOccupied(), 1u);
  EXPECT_EQ(stats.pixels.hit, 1u);

  // The same keys as OctoMap's own ray and end point, in the tree itself.
  const octomap::OcTree& tree = map.tree();
  const octomap::point3d origin = SensorOriginOf(T);
  const octomap::point3d end(1.0123f, 0.0217f, 0.0311f);
  octomap::KeyRay ray;
  ASSERT_TRUE(tree.computeRayKeys(origin, end, ray));
  ASSERT_EQ(ray.size(), 20u);
  for (const octomap::OcTreeKey& k : ray) {
    const octomap::OcTreeNode* n = tree.search(k);
    ASSERT_NE(n, nullptr);
    EXPECT_FALSE(tree.isNodeOccupied(n));
  }
  const octomap::OcTreeNode* end_node = tree.search(end);
  ASSERT_NE(end_node, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(end_node));
  EXPECT_EQ(tree.getNumLeafNodes(), 21u);
}

TEST(SingleRay, BeyondMaxRangeClearsWithoutEndPoint) {
  OccupancyMap map{OccupancyConfig()};
  const Isometry3d T = test::LookAt(kEye, kEye + Eigen::Vector3d::UnitX());
  ASSERT_TRUE(map.insertFrame(OnePixel(6.0f).view(), T).ok());
  // Cut at 4.5 m: the cut lands in voxel 90 (x = 4.5123), which stays unknown as OctoMap does.
  for (int i = 0; i < 90; ++i) EXPECT_EQ(map.classOf(VoxelIndex(i, 0, 0)), VoxelClass::kFree) << i;
  EXPECT_EQ(map.classOf(VoxelIndex(90, 0, 0)), VoxelClass::kUnknown);
  EXPECT_EQ(map.numOccupied(), 0u);
  EXPECT_EQ(map.numFree(), 90u);
}

TEST(SingleRay, InfinitePixelIsAReturnBeyondRange) {
  // REP-118: +inf = no return within the sensor's range; clears like a return beyond it.
  const Isometry3d T = test::LookAt(kEye, kEye + Eigen::Vector3d::UnitX());
  OccupancyMap far{OccupancyConfig()}, inf{OccupancyConfig()};
  InsertStats stats;
  ASSERT_TRUE(far.insertFrame(OnePixel(10.0f).view(), T).ok());
  const float infinity = std::numeric_limits<float>::infinity();
  ASSERT_TRUE(inf.insertFrame(OnePixel(infinity).view(), T, &stats).ok());
  EXPECT_EQ(stats.pixels.max_range, 1u);
  EXPECT_EQ(inf.numFree(), 90u);
  EXPECT_EQ(inf.numOccupied(), 0u);
  EXPECT_EQ(inf.numFree(), far.numFree());
}

TEST(SingleRay, NanPixelClearsOnlyWhenConfigured) {
  const Isometry3d T = test::LookAt(kEye, kEye + Eigen::Vector3d::UnitX());
  OccupancyMap off{OccupancyConfig()};
  EXPECT_FALSE(off.insertFrame(OnePixel(std::nanf("")).view(), T).ok());
  EXPECT_EQ(off.numNodes(), 0u);

  OccupancyConfig config;
  config.nan_clear_range_m = 1.0;
  OccupancyMap on(config);
  InsertStats stats;
  ASSERT_TRUE(on.insertFrame(OnePixel(std::nanf("")).view(), T, &stats).ok());
  EXPECT_EQ(stats.pixels.cleared, 1u);
  EXPECT_EQ(on.numFree(), 20u);
  EXPECT_EQ(on.numOccupied(), 0u);
  EXPECT_EQ(on.classOf(VoxelIndex(20, 0, 0)), VoxelClass::kUnknown);
}

TEST(BadDepths, AreSkippedAndCounted) {
  test::OwnedFrame f = test::RenderBoxes(test::SmallCamera(4, 2), Isometry3d::Identity(), {});
  const float inf = std::numeric_limits<float>::infinity();
  f.depth_m = {std::nanf(""), inf, -inf, 0.0f, -1.0f, 1.0f, std::nanf(""), -0.0f};
  OccupancyMap map{OccupancyConfig()};
  const Isometry3d T = test::LookAt(kEye, kEye + Eigen::Vector3d::UnitX());
  InsertStats stats;
  ASSERT_TRUE(map.insertFrame(f.view(), T, &stats).ok());
  EXPECT_EQ(stats.pixels.hit, 1u);
  EXPECT_EQ(stats.pixels.max_range, 1u);  // +inf: REP-118 "too far", a free ray to max range
  EXPECT_EQ(stats.pixels.skipped, 6u);
  EXPECT_EQ(map.numOccupied(), 1u);

  // A frame with no usable pixel and a frame of the wrong size are refused; the map stays.
  const std::size_t nodes = map.numNodes();
  std::fill(f.depth_m.begin(), f.depth_m.end(), std::nanf(""));
  EXPECT_FALSE(map.insertFrame(f.view(), T).ok());
  DepthFrame wrong_size = f.view();
  wrong_size.depth.width_px = 3;
  EXPECT_FALSE(map.insertFrame(wrong_size, T).ok());
  wrong_size.depth = DepthImageView();
  EXPECT_FALSE(map.insertFrame(wrong_size, T).ok());
  Isometry3d bad = T;
  bad.translation().x() = std::nan("");
  f.depth_m.assign(8, 1.0f);
  EXPECT_FALSE(map.insertFrame(f.view(), bad).ok());
  EXPECT_EQ(map.numNodes(), nodes);
  EXPECT_EQ(map.numOccupied(), 1u);
}

// Every single ray gives exactly computeRayKeys' free keys (random rays avoid exact ties).
TEST(FrameRayCaster, SingleRaysMatchComputeRayKeys) {
  octomap::OcTree tree(0.05);
  FrameRayCaster caster(0.05, 4.5, FreeRayMode::kPerEndVoxel);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-3.0f, 3.0f), dir(-1.0f, 1.0f), len(0.01f, 4.4f);
  for (int n = 0; n < 2000; ++n) {
    const octomap::point3d o(pos(rng), pos(rng), pos(rng));
    const octomap::point3d d = octomap::point3d(dir(rng), dir(rng), dir(rng)).normalized();
    const octomap::point3d e = o + d * len(rng);
    FrameKeys keys;
    caster.computeRays(tree, o, {PixelRay{e, RayKind::kHit, 0, 0}}, 4.5, &keys);
    octomap::KeyRay ray;
    ASSERT_TRUE(tree.computeRayKeys(o, e, ray));
    std::vector<octomap::OcTreeKey> expected(ray.begin(), ray.end());
    ASSERT_EQ(CodesOf(keys.free), CodesOf(expected)) << "ray " << n;
    ASSERT_EQ(keys.hits.size(), 1u);
    EXPECT_EQ(keys.hits[0], tree.coordToKey(e));
  }
}

// With every pixel the frame's key sets are computeUpdate's; with one ray per end voxel, nearly.
TEST(FrameRayCaster, FrameKeysMatchComputeUpdate) {
  // Surfaces off the voxel borders: end points exactly on a border are where OctoMap's forward
  // traversal and ours may round differently.
  const std::vector<test::Box> room = {
      {Eigen::Vector3d(-2.013, -2.021, 0.012), Eigen::Vector3d(3.017, 2.511, 2.613)},
      {Eigen::Vector3d(1.011, -0.513, 0.012), Eigen::Vector3d(1.607, 0.409, 0.807)}};
  const Isometry3d T =
      test::LookAt(Eigen::Vector3d(-1.21, 0.13, 1.07), Eigen::Vector3d(1.3, 0.02, 0.4));
  const test::OwnedFrame owned = test::RenderBoxes(test::SmallCamera(), T, room);
  const DepthFrame frame = owned.view();
  octomap::OcTree tree(0.05);
  std::vector<PixelRay> rays;
  PixelCounts counts;
  PixelRaysOf(frame, T, 4.5, 0.0, &rays, &counts);
  ASSERT_GT(counts.hit, 15000u);
  octomap::Pointcloud cloud;
  for (const PixelRay& r : rays) cloud.push_back(r.point_map);
  octomap::KeySet free_ref, hit_ref;
  tree.computeUpdate(cloud, SensorOriginOf(T), free_ref, hit_ref, 4.5);
  std::vector<octomap::OcTreeKey> free_v(free_ref.begin(), free_ref.end());
  std::vector<octomap::OcTreeKey> hit_v(hit_ref.begin(), hit_ref.end());

  FrameRayCaster exact(0.05, 4.5, FreeRayMode::kEveryPixel);
  FrameKeys keys;
  PixelCounts caster_counts;
  exact.compute(tree, frame, T, 4.5, 0.0, &keys, &caster_counts);
  EXPECT_EQ(caster_counts.hit, counts.hit);
  EXPECT_EQ(caster_counts.skipped, counts.skipped);
  EXPECT_EQ(CodesOf(keys.hits), CodesOf(hit_v));
  EXPECT_EQ(CodesOf(keys.free), CodesOf(free_v));
  EXPECT_EQ(keys.free.size(), CodesOf(keys.free).size());  // unique

  FrameRayCaster fast(0.05, 4.5, FreeRayMode::kPerEndVoxel);
  fast.compute(tree, frame, T, 4.5, 0.0, &keys, &caster_counts);
  EXPECT_EQ(caster_counts.hit, counts.hit);  // every pixel classified once in the two passes
  EXPECT_EQ(caster_counts.skipped, counts.skipped);
  EXPECT_EQ(CodesOf(keys.hits), CodesOf(hit_v));
  const KeyCodes fast_free = CodesOf(keys.free), ref_free = CodesOf(free_v);
  std::vector<std::uint64_t> common;
  std::set_intersection(fast_free.begin(), fast_free.end(), ref_free.begin(), ref_free.end(),
                        std::back_inserter(common));
  EXPECT_GE(double(common.size()) / ref_free.size(), 0.98);
  EXPECT_EQ(common.size(), fast_free.size());  // nothing outside OctoMap's free set
}

}  // namespace
}  // namespace asu::occupancy
