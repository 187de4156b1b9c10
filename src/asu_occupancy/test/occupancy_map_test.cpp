#include "asu_occupancy/occupancy_map.h"

#include <gtest/gtest.h>

#include "synthetic_scene.h"

namespace asu::occupancy {
namespace {

const std::vector<test::Box> kRoom = {
    {Eigen::Vector3d(-3.0, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.6)},
    {Eigen::Vector3d(0.4, -0.5, 0.0), Eigen::Vector3d(1.1, 0.3, 0.8)}};

Isometry3d View(int i) {
  const double a = 0.6 * i;
  return test::LookAt(Eigen::Vector3d(0.1, -0.2, 1.0),
                      Eigen::Vector3d(std::cos(a), std::sin(a), 0.7));
}

TEST(OccupancyMap, HitsWinOverMissesWithinAnUpdate) {
  OccupancyMap map{OccupancyConfig()};
  map.integrateVoxels({VoxelIndex(1, 1, 1)}, {VoxelIndex(1, 1, 1), VoxelIndex(2, 1, 1)});
  EXPECT_FLOAT_EQ(map.logOdds(VoxelIndex(1, 1, 1)), map.tree().getProbHitLog());
  EXPECT_FLOAT_EQ(map.logOdds(VoxelIndex(2, 1, 1)), map.tree().getProbMissLog());
}

TEST(OccupancyMap, ClampedVoxelsAreSkippedAndStayClamped) {
  OccupancyMap map{OccupancyConfig()};
  InsertStats stats;
  for (int i = 0; i < 6; ++i) map.integrateVoxels({}, {VoxelIndex(0, 0, 0)}, &stats);
  EXPECT_EQ(stats.updates_skipped, 1u);  // the sixth miss: already at the lower clamp
  EXPECT_FLOAT_EQ(map.logOdds(VoxelIndex(0, 0, 0)), map.tree().getClampingThresMinLog());
  EXPECT_FLOAT_EQ(map.tree().search(map.tree().coordToKey(0.025, 0.025, 0.025))->getLogOdds(),
                  map.tree().getClampingThresMinLog());
  // Out of the clamp again after a hit.
  map.integrateVoxels({VoxelIndex(0, 0, 0)}, {}, &stats);
  EXPECT_EQ(stats.updates_applied, 1u);
  EXPECT_FLOAT_EQ(map.logOdds(VoxelIndex(0, 0, 0)),
                  map.tree().getClampingThresMinLog() + map.tree().getProbHitLog());
}

TEST(OccupancyMap, StopsGrowingAtMaxNodes) {
  OccupancyConfig config;
  config.max_nodes = 20000;
  OccupancyMap map(config);
  std::size_t refused = 0;
  int i = 0;
  for (; i < 20 && refused == 0; ++i) {
    InsertStats stats;
    const Isometry3d T = View(i);
    const test::OwnedFrame frame = test::RenderBoxes(test::SmallCamera(), T, kRoom);
    ASSERT_TRUE(map.insertFrame(frame.view(), T, &stats).ok());
    refused = stats.voxels_refused;
  }
  ASSERT_GT(refused, 0u);
  EXPECT_TRUE(map.memoryLimitReached());
  const std::size_t known = map.numFree() + map.numOccupied();
  for (int j = 0; j < 5; ++j) {
    InsertStats stats;
    const Isometry3d T = View(i + j);
    const test::OwnedFrame frame = test::RenderBoxes(test::SmallCamera(), T, kRoom);
    ASSERT_TRUE(map.insertFrame(frame.view(), T, &stats).ok());
    EXPECT_GT(stats.voxels_refused, 0u);
    EXPECT_GT(stats.updates_applied + stats.updates_skipped, 0u);  // known voxels still updated
  }
  EXPECT_EQ(map.numFree() + map.numOccupied(), known);
}

TEST(OccupancyMap, InsertStatsDescribeTheFrame) {
  OccupancyMap map{OccupancyConfig()};
  const Isometry3d T = View(0);
  const test::OwnedFrame owned = test::RenderBoxes(test::SmallCamera(), T, kRoom);
  const DepthFrame frame = owned.view();
  InsertStats stats;
  ASSERT_TRUE(map.insertFrame(frame, T, &stats).ok());
  EXPECT_EQ(stats.pixels.hit + stats.pixels.max_range + stats.pixels.skipped, frame.depth.size());
  EXPECT_EQ(stats.updates_applied, stats.hit_voxels + stats.free_voxels);  // all new
  EXPECT_EQ(map.numOccupied(), stats.hit_voxels);
  EXPECT_EQ(map.numFree(), stats.free_voxels);
  EXPECT_GT(map.numFrontier(), 0u);
  EXPECT_GT(stats.insert_ms, 0.0);
  // The same frame again: nothing new, every voxel updated once more.
  ASSERT_TRUE(map.insertFrame(frame, T, &stats).ok());
  EXPECT_EQ(stats.class_changes, 0u);
  EXPECT_EQ(map.numOccupied() + map.numFree(), stats.hit_voxels + stats.free_voxels);
}

}  // namespace
}  // namespace asu::occupancy

namespace asu::occupancy {
namespace {

TEST(OccupancyConfig, ValidateNamesTheField) {
  EXPECT_TRUE(OccupancyConfig().validate().ok());
  const auto message_of = [](void (*change)(OccupancyConfig*)) {
    OccupancyConfig c;
    change(&c);
    return c.validate().message();
  };
  EXPECT_EQ(message_of([](OccupancyConfig* c) { c->max_range_m = -1.0; }).rfind("max_range_m", 0),
            0u);
  EXPECT_EQ(message_of([](OccupancyConfig* c) {
              c->nan_clear_range_m = 9.0;
            }).rfind("nan_clear_range_m", 0),
            0u);
  EXPECT_EQ(message_of([](OccupancyConfig* c) { c->prob_hit = 0.4; }).rfind("prob_hit", 0), 0u);
  EXPECT_EQ(message_of([](OccupancyConfig* c) {
              c->obstacle_max_z_m = 0.0;
            }).rfind("obstacle_min_z_m", 0),
            0u);
  EXPECT_EQ(message_of([](OccupancyConfig* c) { c->voxel_size_m = 0.0; }).rfind("voxel_size_m", 0),
            0u);
  FreeRayMode mode;
  EXPECT_TRUE(FreeRayModeFromName("every_pixel", &mode));
  EXPECT_EQ(mode, FreeRayMode::kEveryPixel);
  EXPECT_FALSE(FreeRayModeFromName("bogus", &mode));
}

}  // namespace
}  // namespace asu::occupancy
