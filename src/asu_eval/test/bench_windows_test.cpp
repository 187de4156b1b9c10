// Window pairs of the incremental-vs-full benchmark: where they lie, and that the incremental
// result on a pair equals a full recompute while recomputing less.
#include "asu_eval/bench_windows.h"

#include <gtest/gtest.h>

#include <cmath>

#include "asu_semantic/semantic_input.h"
#include "shipped_model.h"

namespace asu::semantic {
namespace {

using test::LoadShippedModel;

// Every block of the box [0, nx) x [0, ny) x [0, nz), unobserved.
fusion::TsdfVolume BoxVolume(int nx, int ny, int nz) {
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) volume.allocateBlock(BlockIndex(x, y, z));
  return volume;
}

// A floor with bumps and a wall along y = 0.5 m, observed within the truncation band, coloured
// by position: blocks differ from each other, so equal results are not a coincidence.
void AddSurfaces(fusion::TsdfVolume* volume) {
  const double s = volume->config().voxel_size_m, trunc = volume->config().truncation_distance_m;
  for (const auto& kv : volume->blocks()) {
    fusion::TsdfBlock& b = *kv.second;
    for (int i = 0; i < kBlockVoxels; ++i) {
      const VoxelIndex v = b.index * kBlockSizeVoxels + VoxelIndex(i % 8, (i / 8) % 8, i / 64);
      const Eigen::Vector3d p = VoxelCenter(v, s);
      const double floor_m = 0.2 + 0.1 * std::sin(1.3 * p.x()) * std::cos(0.7 * p.y());
      const double d = std::min(p.z() - floor_m, std::abs(p.y() - 0.5));
      if (std::abs(d) >= trunc) continue;
      b.tsdf_m[i] = static_cast<float>(d);
      b.weight[i] = 2.0f;
      b.rgb[3 * i] = static_cast<std::uint8_t>(v.x() * 7);
      b.rgb[3 * i + 1] = static_cast<std::uint8_t>(v.y() * 13);
      b.rgb[3 * i + 2] = static_cast<std::uint8_t>(v.z() * 29);
    }
  }
}

TEST(BenchWindows, ShiftForOverlap) {
  EXPECT_EQ(ShiftForOverlap(16, 0.5), 8);
  EXPECT_EQ(ShiftForOverlap(16, 0.75), 4);
  EXPECT_EQ(ShiftForOverlap(16, 0.0), 16);
  EXPECT_EQ(ShiftForOverlap(16, 0.99), 1);  // never 0: B must bring something new
}

TEST(BenchWindows, PairsLieInsideTheVolumeAndAreShiftedCopies) {
  const fusion::TsdfVolume volume = BoxVolume(40, 30, 3);
  WindowConfig config;  // 16 x 16 blocks: 768 blocks per window here
  const std::vector<WindowPair> pairs = ChooseWindowPairs(volume, 0.5, config, 7);
  ASSERT_EQ(pairs.size(), 4u);
  for (const WindowPair& p : pairs) {
    EXPECT_EQ(p.shift_blocks, 8);
    EXPECT_EQ(p.a_max - p.a_min, BlockIndex(15, 15, 2));
    EXPECT_GE(p.a_min.x(), 0);
    EXPECT_LE(p.a_max.x() + p.shift_blocks, 39);  // B inside the volume too
    EXPECT_LE(p.a_max.y(), 29);
    ASSERT_EQ(p.a.size(), 768u);
    ASSERT_EQ(p.b.size(), 768u);
    for (std::size_t i = 0; i < p.a.size(); ++i) EXPECT_EQ(p.b[i], p.a[i] + BlockIndex(8, 0, 0));
    EXPECT_EQ(BlocksNotIn(p.b, p.a).size(), 384u);  // half of B is new
    EXPECT_EQ(UnionOfBlocks(p.a, p.b).size(), 768u + 384u);
  }
  // Deterministic from the seed; distinct positions.
  const std::vector<WindowPair> again = ChooseWindowPairs(volume, 0.5, config, 7);
  ASSERT_EQ(again.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(again[i].a_min, pairs[i].a_min);
    for (std::size_t k = 0; k < i; ++k) EXPECT_NE(pairs[k].a_min, pairs[i].a_min);
  }
}

TEST(BenchWindows, TooSmallVolumesGiveNoPairs) {
  WindowConfig config;
  EXPECT_TRUE(ChooseWindowPairs(BoxVolume(20, 16, 1), 0.5, config, 1).empty());  // 256 < 300
  EXPECT_TRUE(ChooseWindowPairs(fusion::TsdfVolume{fusion::TsdfConfig()}, 0.5, config, 1).empty());
  config.min_blocks = 200;  // now the one position there is qualifies
  EXPECT_FALSE(ChooseWindowPairs(BoxVolume(24, 16, 1), 0.5, config, 1).empty());
}

TEST(BenchWindows, MaxProbDiffNeedsTheSameLayout) {
  auto model = LoadShippedModel();
  ASSERT_NE(model, nullptr);
  fusion::TsdfVolume small = BoxVolume(3, 3, 1), large = BoxVolume(4, 3, 1);
  AddSurfaces(&small);
  AddSurfaces(&large);
  SemanticMap a(model, SemanticMapConfig()), b(model, SemanticMapConfig());
  a.markAll(small);
  b.markAll(large);
  ASSERT_TRUE(a.update(small, nullptr).ok());
  ASSERT_TRUE(b.update(large, nullptr).ok());
  bool same = true;
  EXPECT_TRUE(std::isinf(MaxProbDiff(a, b, &same)));
  EXPECT_FALSE(same);
  std::size_t compared = 0;
  EXPECT_EQ(MaxProbDiff(a, a, &same, &compared), 0.0);
  EXPECT_TRUE(same);
  EXPECT_EQ(compared, a.numSurfaceVoxels() * kNumClasses);
}

TEST(BenchWindows, IncrementalOnAPairEqualsAFullRecomputeAndDoesLess) {
  auto model = LoadShippedModel();
  ASSERT_NE(model, nullptr);
  fusion::TsdfVolume volume = BoxVolume(16, 5, 1);
  AddSurfaces(&volume);
  WindowConfig config;
  config.length_blocks = 8;
  config.width_blocks = 5;
  config.min_blocks = 40;
  config.pairs_per_volume = 1;
  for (double overlap : {0.5, 0.75}) {
    const std::vector<WindowPair> pairs = ChooseWindowPairs(volume, overlap, config, 3);
    ASSERT_EQ(pairs.size(), 1u);
    WindowComparison c;
    ASSERT_TRUE(CompareIncrementalToFull(model, volume, pairs[0], &c).ok());
    EXPECT_EQ(c.blocks_a, 40u);
    EXPECT_EQ(c.blocks_b, 40u);
    EXPECT_EQ(c.blocks_new, overlap == 0.5 ? 20u : 10u);
    EXPECT_TRUE(c.same_layout);
    EXPECT_LE(c.max_abs_diff, 1e-5) << "overlap " << overlap;
    EXPECT_GT(c.compared_values, 0u);
    // Every block of the volume has a surface voxel (the floor): the incremental update runs the
    // new blocks plus the slab of old ones next to them, the full run all of B.
    const std::size_t slab = 5;
    EXPECT_EQ(c.recomputed_full, 40u);
    EXPECT_EQ(c.recomputed_incremental, c.blocks_new + slab) << "overlap " << overlap;
    EXPECT_GT(c.full_ms, 0.0);
    EXPECT_GT(c.incremental_ms, 0.0);
  }
}

}  // namespace
}  // namespace asu::semantic
