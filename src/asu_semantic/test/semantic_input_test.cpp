// The network input encoding and the surface voxel definition.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "asu_semantic/semantic_input.h"

namespace asu::semantic {
namespace {

int Linear(int x, int y, int z) { return x + kBlockSizeVoxels * (y + kBlockSizeVoxels * z); }

fusion::TsdfBlock* FreeBlock(fusion::TsdfVolume* volume, const BlockIndex& index) {
  fusion::TsdfBlock* b = volume->allocateBlock(index);
  for (int i = 0; i < kBlockVoxels; ++i) {
    b->tsdf_m[i] = 0.15f;
    b->weight[i] = 2.0f;
  }
  return b;
}

TEST(SurfaceMask, FindsAGrazingFloorOutsideTheBand) {
  // A floor seen at a grazing angle: the voxels just above and below store +-0.077 m (more than
  // the 0.0375 m band), so only the zero crossing finds it.
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  fusion::TsdfBlock* b = FreeBlock(&volume, BlockIndex(0, 0, 0));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      b->tsdf_m[Linear(x, y, 2)] = -0.080f;
      b->tsdf_m[Linear(x, y, 3)] = 0.077f;
      b->tsdf_m[Linear(x, y, 1)] = -0.15f;
      b->tsdf_m[Linear(x, y, 0)] = -0.15f;
    }
  std::uint8_t mask[kBlockVoxels];
  EXPECT_EQ(SurfaceMask(volume, *b, mask), 64);
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) EXPECT_EQ(mask[Linear(x, y, z)], z == 3 ? 1 : 0);
  EXPECT_TRUE(HasSurfaceVoxel(volume, *b));
}

TEST(SurfaceMask, ReadsTheNeighbourBlockAcrossAFace) {
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  fusion::TsdfBlock* a = FreeBlock(&volume, BlockIndex(0, 0, 0));
  std::uint8_t mask[kBlockVoxels];
  EXPECT_EQ(SurfaceMask(volume, *a, mask), 0);
  EXPECT_FALSE(HasSurfaceVoxel(volume, *a));
  // The +x neighbour is behind the surface (-0.1 at its first layer); a's last layer (0.05 m,
  // outside the band) is the nearer side of the crossing, so it is surface and b's is not.
  fusion::TsdfBlock* b = FreeBlock(&volume, BlockIndex(1, 0, 0));
  for (int i = 0; i < kBlockVoxels; ++i) b->tsdf_m[i] = (i % 8 == 0) ? -0.1f : -0.15f;
  a = volume.findBlock(BlockIndex(0, 0, 0));
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y) a->tsdf_m[Linear(7, y, z)] = 0.05f;
  EXPECT_EQ(SurfaceMask(volume, *a, mask), 64);
  EXPECT_EQ(mask[Linear(7, 3, 3)], 1);
  EXPECT_EQ(mask[Linear(6, 3, 3)], 0);
  EXPECT_EQ(SurfaceMask(volume, *b, mask), 0);
}

TEST(SurfaceMask, IgnoresUnobservedAndNonFiniteVoxels) {
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  fusion::TsdfBlock* b = FreeBlock(&volume, BlockIndex(2, -1, 0));
  b->tsdf_m[Linear(4, 4, 4)] = 0.0f;
  b->weight[Linear(4, 4, 4)] = 0.0f;  // unobserved
  b->tsdf_m[Linear(1, 1, 1)] = NAN;
  b->tsdf_m[Linear(1, 1, 2)] = -0.1f;  // next to the NaN only through z; its other neighbours
  std::uint8_t mask[kBlockVoxels];
  SurfaceMask(volume, *b, mask);
  EXPECT_EQ(mask[Linear(4, 4, 4)], 0);
  EXPECT_EQ(mask[Linear(1, 1, 1)], 0);
  EXPECT_EQ(mask[Linear(1, 1, 2)], 1);  // crossing to its free neighbours
}

TEST(EncodeBlockInput, LaysOutChannelsAndNeighbours) {
  fusion::TsdfConfig config;
  fusion::TsdfVolume volume(config);
  const BlockIndex centre(1, 2, 3);
  fusion::TsdfBlock* c = volume.allocateBlock(centre);
  c->tsdf_m[Linear(0, 0, 0)] = -0.075f;
  c->weight[Linear(0, 0, 0)] = 1.0f;
  c->rgb[0] = 255;
  c->rgb[1] = 0;
  c->rgb[2] = 51;
  // A voxel of the (-1, +1, 0) neighbour: cube coordinates x = 7, y = 16 + 2, z = 8 + 5.
  fusion::TsdfBlock* n = volume.allocateBlock(centre + BlockIndex(-1, 1, 0));
  n->tsdf_m[Linear(7, 2, 5)] = 0.3f;  // clamped to 1
  n->weight[Linear(7, 2, 5)] = 4.0f;
  std::vector<float> cube(kInputFloats, -9.0f);
  int nonfinite = -1;
  EncodeBlockInput(volume, centre, cube.data(), &nonfinite);
  EXPECT_EQ(nonfinite, 0);
  auto at = [&](int ch, int x, int y, int z) {
    return cube[ch * kInputVoxels + x + kInputSizeVoxels * (y + kInputSizeVoxels * z)];
  };
  EXPECT_FLOAT_EQ(at(0, 8, 8, 8), -0.5f);
  EXPECT_FLOAT_EQ(at(1, 8, 8, 8), 1.0f);
  EXPECT_FLOAT_EQ(at(2, 8, 8, 8), 0.5f);
  EXPECT_FLOAT_EQ(at(3, 8, 8, 8), -0.5f);
  EXPECT_FLOAT_EQ(at(4, 8, 8, 8), 51.0f / 255.0f - 0.5f);
  EXPECT_FLOAT_EQ(at(0, 7, 18, 13), 1.0f);
  EXPECT_FLOAT_EQ(at(1, 7, 18, 13), 1.0f);
  // Unobserved everywhere else: zeros in channels 0-4.
  EXPECT_FLOAT_EQ(at(0, 9, 8, 8), 0.0f);
  EXPECT_FLOAT_EQ(at(1, 9, 8, 8), 0.0f);
  EXPECT_FLOAT_EQ(at(1, 0, 0, 0), 0.0f);
  // Height: cube layer z is voxel 3 * 8 - 8 + z; its centre in metres, offset and scaled.
  for (int z : {0, 8, 23}) {
    const double z_m = (3 * 8 - 8 + z + 0.5) * config.voxel_size_m;
    EXPECT_NEAR(at(5, 5, 11, z), (z_m - kHeightOffsetM) / kHeightScaleM, 1e-6);
  }
  // A non-finite neighbour voxel is read as unobserved and counted.
  n->tsdf_m[Linear(0, 0, 0)] = NAN;
  n->weight[Linear(0, 0, 0)] = 1.0f;
  EncodeBlockInput(volume, centre, cube.data(), &nonfinite);
  EXPECT_EQ(nonfinite, 1);
  EXPECT_FLOAT_EQ(at(1, 0, 8, 8), 0.0f);
}

}  // namespace
}  // namespace asu::semantic
