#include "asu_eval/label_targets.h"

#include <gtest/gtest.h>

#include <vector>

#include "asu_semantic/semantic_input.h"

namespace asu::semantic {
namespace {

constexpr double kVoxelM = 0.05;

sim::GroundTruthGrid Grid(const std::vector<sim::LabeledVoxel>& voxels) {
  sim::GroundTruthGrid grid;
  grid.voxel_size_m = kVoxelM;
  grid.voxels = voxels;
  return grid;
}

TEST(GroundTruthLookupTest, OwnLabelWins) {
  const GroundTruthLookup lookup(Grid({{VoxelIndex(1, 2, 3), 8, 40}, {VoxelIndex(1, 2, 4), 1, 2}}));
  EXPECT_EQ(lookup.size(), 2u);
  ClassId c = 99;
  InstanceId inst = 99;
  ASSERT_TRUE(lookup.targetFor(VoxelIndex(1, 2, 3), &c, &inst));
  EXPECT_EQ(c, 8);
  EXPECT_EQ(inst, 40);
}

TEST(GroundTruthLookupTest, NoLabelNearIsFalseAndLeavesOutputs) {
  const GroundTruthLookup lookup(Grid({{VoxelIndex(0, 0, 0), 1, 1}}));
  ClassId c = 99;
  InstanceId inst = 77;
  EXPECT_FALSE(lookup.targetFor(VoxelIndex(2, 0, 0), &c, &inst));  // two voxels away
  EXPECT_FALSE(lookup.targetFor(VoxelIndex(-2, 1, 1), &c, &inst));
  EXPECT_EQ(c, 99);
  EXPECT_EQ(inst, 77);
  EXPECT_TRUE(lookup.targetFor(VoxelIndex(1, 1, 1), &c, &inst));  // corner neighbour counts
  EXPECT_EQ(c, 1);
}

TEST(GroundTruthLookupTest, ClassZeroIsNoGroundTruth) {
  const GroundTruthLookup lookup(Grid({{VoxelIndex(0, 0, 0), 0, 5}, {VoxelIndex(1, 0, 0), 6, 9}}));
  EXPECT_EQ(lookup.size(), 1u);
  ClassId c = 99;
  InstanceId inst = 99;
  // (0,0,0) holds class 0: the neighbour (1,0,0) decides.
  ASSERT_TRUE(lookup.targetFor(VoxelIndex(0, 0, 0), &c, &inst));
  EXPECT_EQ(c, 6);
  EXPECT_EQ(inst, 9);
  EXPECT_FALSE(lookup.targetFor(VoxelIndex(-1, 0, 0), &c, &inst));  // only the class-0 voxel near
}

TEST(GroundTruthLookupTest, MostFrequentNeighbourClassWins) {
  const VoxelIndex v(10, -4, 7);
  const GroundTruthLookup lookup(Grid({{v + VoxelIndex(-1, -1, -1), 1, 3},
                                       {v + VoxelIndex(1, 0, 0), 6, 20},
                                       {v + VoxelIndex(0, 1, 0), 6, 21},
                                       {v + VoxelIndex(0, 0, 1), 1, 4}}));
  ClassId c = 0;
  InstanceId inst = 0;
  // Classes 1 and 6 twice each: the tie goes to the smaller id, with the instance of its first
  // neighbour in (dz, dy, dx) order: (-1,-1,-1) comes before (0,0,1).
  ASSERT_TRUE(lookup.targetFor(v, &c, &inst));
  EXPECT_EQ(c, 1);
  EXPECT_EQ(inst, 3);

  const GroundTruthLookup majority(Grid({{v + VoxelIndex(-1, 0, 0), 1, 3},
                                         {v + VoxelIndex(1, 1, 1), 9, 30},
                                         {v + VoxelIndex(0, 1, 0), 9, 31},
                                         {v + VoxelIndex(-1, 1, 1), 9, 32}}));
  ASSERT_TRUE(majority.targetFor(v, &c, &inst));
  EXPECT_EQ(c, 9);
  // Scan order dz, dy, dx: (0,1,0) [dz 0] precedes (-1,1,1) and (1,1,1) [dz 1], whatever the
  // order of the grid's list.
  EXPECT_EQ(inst, 31);
}

TEST(GroundTruthLookupTest, InstanceFollowsScanOrderWithinTheClass) {
  const VoxelIndex v(0, 0, 0);
  // dz = -1 precedes dz = 0 precedes dz = 1; within a plane dy, then dx.
  const GroundTruthLookup lookup(Grid({{v + VoxelIndex(1, 1, 1), 4, 100},
                                       {v + VoxelIndex(1, -1, 0), 4, 101},
                                       {v + VoxelIndex(-1, -1, 0), 4, 102}}));
  ClassId c = 0;
  InstanceId inst = 0;
  ASSERT_TRUE(lookup.targetFor(v, &c, &inst));
  EXPECT_EQ(c, 4);
  EXPECT_EQ(inst, 102);
}

// A block with a few voxels set: observed surface voxels, observed free space, unobserved.
fusion::TsdfBlock MakeBlock(const BlockIndex& index) {
  fusion::TsdfBlock block(index, kBlockSizeVoxels);
  for (int i = 0; i < kBlockVoxels; ++i) {
    block.tsdf_m[i] = 0.15f;  // free space, far from the surface
    block.weight[i] = 3.0f;
  }
  return block;
}

int Linear(int x, int y, int z) { return x + kBlockSizeVoxels * (y + kBlockSizeVoxels * z); }

TEST(TargetsForBlockTest, OnlySurfaceVoxelsWithGroundTruthGetTargets) {
  const BlockIndex bi(-1, 2, 0);
  const VoxelIndex origin = bi * kBlockSizeVoxels;  // (-8, 16, 0)
  fusion::TsdfBlock block = MakeBlock(bi);
  block.tsdf_m[Linear(1, 2, 3)] = 0.01f;   // surface, own GT
  block.tsdf_m[Linear(4, 4, 4)] = -0.02f;  // surface, GT at a neighbour
  block.tsdf_m[Linear(7, 7, 7)] = 0.0f;    // surface, no GT near
  block.tsdf_m[Linear(0, 0, 0)] = 0.0f;    // on the surface but unobserved
  block.weight[Linear(0, 0, 0)] = 0.0f;
  block.tsdf_m[Linear(2, 2, 3)] = 0.04f;  // beyond the band (0.75 voxel = 0.0375 m)
  const GroundTruthLookup lookup(Grid({{origin + VoxelIndex(1, 2, 3), 8, 11},
                                       {origin + VoxelIndex(5, 4, 4), 2, 12},
                                       {origin + VoxelIndex(0, 0, 0), 1, 13},
                                       {origin + VoxelIndex(2, 2, 3), 1, 14}}));
  std::vector<std::uint8_t> classes(kBlockVoxels, 0);
  std::vector<std::uint16_t> instances(kBlockVoxels, 7);
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  *volume.allocateBlock(bi) = block;
  EXPECT_EQ(TargetsForBlock(volume, block, lookup, classes.data(), instances.data()), 2);
  for (int i = 0; i < kBlockVoxels; ++i) {
    if (i == Linear(1, 2, 3)) {
      EXPECT_EQ(classes[i], 8);
      EXPECT_EQ(instances[i], 11);
    } else if (i == Linear(4, 4, 4)) {
      EXPECT_EQ(classes[i], 2);
      EXPECT_EQ(instances[i], 12);
    } else {
      EXPECT_EQ(classes[i], kNoTargetClass) << "voxel " << i;
      EXPECT_EQ(instances[i], kNoTargetInstance) << "voxel " << i;
    }
  }
}

TEST(TargetsForBlockTest, AgreesWithTargetForOnEverySurfaceVoxel) {
  // A slanted surface through the block and a ground-truth plane next to it.
  const BlockIndex bi(3, -2, 1);
  const VoxelIndex origin = bi * kBlockSizeVoxels;
  fusion::TsdfBlock block(bi, kBlockSizeVoxels);
  std::vector<sim::LabeledVoxel> gt;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        const int i = Linear(x, y, z);
        block.tsdf_m[i] = static_cast<float>((x + 0.5 * y - 4.0) * 0.02);
        block.weight[i] = (z == 5) ? 0.0f : 1.0f;
        if (x == 4 && y % 3 != 0) {
          gt.push_back({origin + VoxelIndex(x, y, z), static_cast<ClassId>(1 + z % 3),
                        static_cast<InstanceId>(y)});
        }
      }
  const GroundTruthLookup lookup(Grid(gt));
  std::vector<std::uint8_t> classes(kBlockVoxels);
  std::vector<std::uint16_t> instances(kBlockVoxels);
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  *volume.allocateBlock(bi) = block;
  std::uint8_t surface[kBlockVoxels];
  SurfaceMask(volume, block, surface);
  const int n = TargetsForBlock(volume, block, lookup, classes.data(), instances.data());
  int expected = 0;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        const int i = Linear(x, y, z);
        ClassId c = 0;
        InstanceId inst = 0;
        const bool want = surface[i] &&
                          lookup.targetFor(origin + VoxelIndex(x, y, z), &c, &inst);
        expected += want;
        EXPECT_EQ(classes[i], want ? c : kNoTargetClass) << x << " " << y << " " << z;
        EXPECT_EQ(instances[i], want ? inst : kNoTargetInstance) << x << " " << y << " " << z;
      }
  EXPECT_EQ(n, expected);
  EXPECT_GT(n, 10);  // the case exercises both own and neighbour labels
}

}  // namespace
}  // namespace asu::semantic
