#include "asu_occupancy/obstacle_map_2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "asu_occupancy/occupancy_map.h"

namespace asu::occupancy {
namespace {

// Default band [0.05, 1.2] m: voxel z indices 1 (centre 0.075) to 23 (centre 1.175).
TEST(ObstacleMap, IgnoresFloorAndWhatIsAboveTheRobot) {
  OccupancyMap map{OccupancyConfig()};
  std::vector<VoxelIndex> hits = {
      VoxelIndex(0, 0, 0),    // floor (centre 0.025 m)
      VoxelIndex(1, 0, 0),    // floor
      VoxelIndex(1, 0, 30),   // a lamp at 1.525 m, above the robot
      VoxelIndex(2, 0, 0),    // floor ...
      VoxelIndex(2, 0, 10),   // ... and a table top at 0.525 m in the same column
      VoxelIndex(3, 0, 23),   // 1.175 m: still in the band
      VoxelIndex(4, 0, 24)};  // 1.225 m: above it
  std::vector<VoxelIndex> free;
  for (int x = 0; x <= 5; ++x) free.emplace_back(x, 0, 5);  // free at 0.275 m in every column
  map.integrateVoxels(hits, free);
  const ObstacleGrid grid = map.obstacleGrid();
  auto cell = [&](int ix, int iy) {
    std::size_t i;
    EXPECT_TRUE(grid.geometry.indexOf((ix + 0.5) * 0.05, (iy + 0.5) * 0.05, &i));
    return grid.cells[i];
  };
  EXPECT_EQ(cell(0, 0), kCellFree);
  EXPECT_EQ(cell(1, 0), kCellFree);
  EXPECT_EQ(cell(2, 0), kCellOccupied);
  EXPECT_EQ(cell(3, 0), kCellOccupied);
  EXPECT_EQ(cell(4, 0), kCellFree);
  EXPECT_EQ(cell(5, 0), kCellFree);
  EXPECT_EQ(cell(0, 1), kCellUnknown);
  EXPECT_EQ(grid.cells.size(), std::size_t(grid.geometry.width) * grid.geometry.height);

  // A column with only floor is unknown; one turned free again by misses becomes free.
  map.integrateVoxels({VoxelIndex(7, 0, 0)}, {});
  EXPECT_EQ(map.obstacleGrid().cells[0], kCellUnknown);  // far corner of the grid
  for (int i = 0; i < 3; ++i) map.integrateVoxels({}, {VoxelIndex(2, 0, 10)});
  EXPECT_EQ(map.classOf(VoxelIndex(2, 0, 10)), VoxelClass::kFree);
  std::size_t i;
  const ObstacleGrid after = map.obstacleGrid();
  ASSERT_TRUE(after.geometry.indexOf(0.125, 0.025, &i));
  EXPECT_EQ(after.cells[i], kCellFree);
  ASSERT_TRUE(after.geometry.indexOf(0.375, 0.025, &i));
  EXPECT_EQ(after.cells[i], kCellUnknown);  // only floor in column 7
}

TEST(ObstacleMap, DistanceQueryUsesTheField) {
  OccupancyMap map{OccupancyConfig()};
  std::vector<VoxelIndex> free;
  for (int x = -10; x <= 10; ++x) {
    for (int y = -10; y <= 10; ++y) free.emplace_back(x, y, 4);
  }
  map.integrateVoxels({VoxelIndex(3, 4, 8)}, free);
  // From cell (0, 0) to cell (3, 4): 5 cells = 0.25 m between centres.
  EXPECT_NEAR(map.distanceToObstacleM(0.025, 0.025), 0.25, 1e-6);
  EXPECT_NEAR(map.distanceToObstacleM(0.175, 0.225), 0.0, 1e-6);
  EXPECT_TRUE(std::isnan(map.distanceToObstacleM(50.0, 0.0)));
  // A second obstacle closer by.
  map.integrateVoxels({VoxelIndex(-1, 0, 8)}, {});
  EXPECT_NEAR(map.distanceToObstacleM(0.025, 0.025), 0.05, 1e-6);
}

// The distance transform and the field of a grid: asu_core's grid_2d_test.cpp.

}  // namespace
}  // namespace asu::occupancy
