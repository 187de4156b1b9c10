#include "asu_core/voxel_grid.h"

#include <gtest/gtest.h>

namespace asu {

TEST(VoxelGrid, IndexAndCenterAreConsistent) {
  const double s = 0.05;
  EXPECT_EQ(VoxelIndexOf(Eigen::Vector3d(0.01, -0.01, 0.049), s), VoxelIndex(0, -1, 0));
  const VoxelIndex v(-3, 7, 2);
  EXPECT_EQ(VoxelIndexOf(VoxelCenter(v, s), s), v);
}

TEST(VoxelGrid, BlockIndexFloorsNegatives) {
  EXPECT_EQ(BlockIndexOf(VoxelIndex(-1, 0, 7), 8), BlockIndex(-1, 0, 0));
  EXPECT_EQ(BlockIndexOf(VoxelIndex(-8, -9, 8), 8), BlockIndex(-1, -2, 1));
  EXPECT_EQ(FloorDiv(-16, 8), -2);
}

}  // namespace asu
