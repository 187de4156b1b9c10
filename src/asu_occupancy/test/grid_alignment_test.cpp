// OctoMap's keys at 0.05 m name asu_core's voxel cells.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <octomap/OcTree.h>

#include "asu_core/voxel_grid.h"
#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

TEST(GridAlignment, KeyCentresAreVoxelCentres) {
  octomap::OcTree tree(kDefaultVoxelSizeM);
  for (int i : {-32768, -1000, -1, 0, 1, 7, 999, 32767}) {
    const octomap::key_type k = static_cast<octomap::key_type>(i + kKeyOffset);
    EXPECT_DOUBLE_EQ(tree.keyToCoord(k), (i + 0.5) * 0.05) << i;
    EXPECT_DOUBLE_EQ(tree.keyToCoord(k), VoxelCenter(VoxelIndex(i, 0, 0), 0.05).x());
  }
}

TEST(GridAlignment, PointsMapToTheSameCell) {
  octomap::OcTree tree(kDefaultVoxelSizeM);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> coord(-40.0, 40.0);
  int tested = 0;
  for (int n = 0; n < 100000; ++n) {
    const Eigen::Vector3d p(coord(rng), coord(rng), coord(rng));
    // Away from borders (within 1e-9 m the two roundings may differ, see octree_keys.h).
    const Eigen::Vector3d frac = (p / 0.05).array() - (p / 0.05).array().floor();
    if ((frac.array() < 1e-7).any() || (frac.array() > 1.0 - 1e-7).any()) continue;
    const octomap::OcTreeKey key = tree.coordToKey(p.x(), p.y(), p.z());
    ASSERT_EQ(VoxelIndexOfKey(key), VoxelIndexOf(p, 0.05));
    octomap::OcTreeKey back;
    ASSERT_TRUE(KeyOfVoxelIndex(VoxelIndexOf(p, 0.05), &back));
    ASSERT_EQ(back, key);
    ++tested;
  }
  EXPECT_GT(tested, 99000);
}

TEST(GridAlignment, BorderRoundingIsKnown) {
  // 0.15 / 0.05 rounds to 2.999..., 0.15 * (1 / 0.05) to 3: the border point 0.15 m is voxel 2
  // for asu_core and voxel 3 for OctoMap. Documented; both name the same cells.
  octomap::OcTree tree(kDefaultVoxelSizeM);
  EXPECT_EQ(int(tree.coordToKey(0.15)) - kKeyOffset, 3);
  EXPECT_EQ(VoxelIndexOf(Eigen::Vector3d(0.15, 0, 0), 0.05).x(), 2);
}

TEST(GridAlignment, MortonCodesRoundTripAndOrderChildren) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> k(0, 65535);
  for (int n = 0; n < 10000; ++n) {
    const octomap::OcTreeKey key(k(rng), k(rng), k(rng));
    ASSERT_EQ(KeyOfMorton(MortonOfKey(key)), key);
    // The top three bits are OctoMap's child index at the root.
    ASSERT_EQ(MortonOfKey(key) >> 45, octomap::computeChildIdx(key, 15));
  }
}

}  // namespace
}  // namespace asu::occupancy
